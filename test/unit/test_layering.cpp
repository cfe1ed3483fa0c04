// The house rule: core folders include no ROS header. Debian installs ROS
// headers in /usr/include, so the compiler cannot catch this; this scan does.
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

const std::vector<std::string> CORE_MODULES = {"common", "config", "evidence", "control", "sim", "bridge", "pipeline"};

// #include <ros/...>, <tf2_ros/...>, <nodelet/...>, <pluginlib/...>, <*_msgs/...>,
// our own ros/ wrappers, and the generated ROS messages of this package.
const std::regex FORBIDDEN(
    R"(^\s*#\s*include\s*[<"]\s*(ros/|tf2_ros/|nodelet/|pluginlib/|rosbag/|message_filters/|diagnostic_updater/|)"
    R"([A-Za-z0-9_]*_msgs/|XmlRpc|human_friendly_robot/ros/|human_friendly_robot/[A-Z]))");

void listFiles(const std::string& dir, std::vector<std::string>& out)
{
  DIR* d = opendir(dir.c_str());
  if (!d) return;
  while (dirent* e = readdir(d))
  {
    const std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    const std::string path = dir + "/" + name;
    struct stat st{};
    if (stat(path.c_str(), &st) != 0) continue;
    if (S_ISDIR(st.st_mode))
      listFiles(path, out);
    else if (std::regex_search(name, std::regex(R"(\.(h|hpp|cpp|cc)$)")))
      out.push_back(path);
  }
  closedir(d);
}

std::vector<std::string> coreFiles(const std::string& root)
{
  std::vector<std::string> files;
  for (const auto& m : CORE_MODULES)
  {
    listFiles(root + "/include/human_friendly_robot/" + m, files);
    listFiles(root + "/src/" + m, files);
  }
  return files;
}

/// "file:line: text" for each forbidden include in @p files.
std::vector<std::string> violations(const std::vector<std::string>& files)
{
  std::vector<std::string> out;
  for (const auto& f : files)
  {
    std::ifstream in(f);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      if (std::regex_search(line, FORBIDDEN)) out.push_back(f + ":" + std::to_string(n) + ": " + line);
  }
  return out;
}

/// Files among @p files whose includes match @p pattern, except those whose
/// path matches @p allowed.
std::vector<std::string> includesOutside(const std::vector<std::string>& files, const std::regex& pattern,
                                         const std::regex& allowed)
{
  std::vector<std::string> out;
  for (const auto& f : files)
  {
    if (std::regex_search(f, allowed)) continue;
    std::ifstream in(f);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      if (std::regex_search(line, pattern)) out.push_back(f + ":" + std::to_string(n) + ": " + line);
  }
  return out;
}

}  // namespace

TEST(Layering, OpenCvOnlyInRendering)
{
  const std::regex opencv(R"(^\s*#\s*include\s*[<"]opencv)");
  const std::regex renderer(R"(/sim/render[^/]*$)");
  std::string report;
  for (const auto& v : includesOutside(coreFiles(HFR_SOURCE_DIR), opencv, renderer)) report += v + "\n";
  EXPECT_TRUE(report.empty()) << "OpenCV outside sim/render*:\n" << report;
}

TEST(Layering, LcmOnlyInTheBridge)
{
  const std::regex lcm(R"(^\s*#\s*include\s*[<"](lcm/|hfr_lcm/))");
  const std::regex bridge(R"(/bridge/[^/]*$)");
  std::string report;
  for (const auto& v : includesOutside(coreFiles(HFR_SOURCE_DIR), lcm, bridge)) report += v + "\n";
  EXPECT_TRUE(report.empty()) << "LCM outside bridge/:\n" << report;
}

TEST(Layering, CoreFoldersIncludeNoRosHeaders)
{
  const std::vector<std::string> files = coreFiles(HFR_SOURCE_DIR);
  ASSERT_FALSE(files.empty()) << "no core sources found under " << HFR_SOURCE_DIR;
  std::string report;
  for (const auto& v : violations(files)) report += v + "\n";
  EXPECT_TRUE(report.empty()) << "ROS includes in core code:\n" << report;
}

TEST(Layering, ScannerCatchesEachForbiddenForm)
{
  // The scanner itself must not be a test that cannot fail.
  char dir_template[] = "/tmp/hfr_layering_XXXXXX";
  const std::string dir = mkdtemp(dir_template);
  const std::vector<std::string> bad = {"#include <ros/ros.h>", "#include \"ros/time.h\"",
                                        "  #  include <tf2_ros/buffer.h>", "#include <nodelet/nodelet.h>",
                                        "#include <pluginlib/class_list_macros.hpp>",
                                        "#include <sensor_msgs/Range.h>",
                                        "#include \"human_friendly_robot/ros/params.h\"",
                                        "#include <human_friendly_robot/HumanZones.h>"};
  const std::vector<std::string> good = {"#include <Eigen/Core>", "#include \"human_friendly_robot/common/geometry.h\"",
                                         "#include <lcm/lcm-cpp.hpp>", "// #include is discussed here",
                                         "#include <hfr_lcm/sensor_frame_t.hpp>"};
  for (size_t i = 0; i < bad.size(); ++i)
  {
    const std::string f = dir + "/bad" + std::to_string(i) + ".cpp";
    std::ofstream(f) << "int a;\n" << bad[i] << "\n";
    EXPECT_EQ(violations({f}).size(), 1u) << bad[i];
  }
  for (size_t i = 0; i < good.size(); ++i)
  {
    const std::string f = dir + "/good" + std::to_string(i) + ".cpp";
    std::ofstream(f) << good[i] << "\n";
    EXPECT_TRUE(violations({f}).empty()) << good[i];
  }
}
