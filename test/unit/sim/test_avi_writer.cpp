// The MJPG .avi container: a RIFF structure that players and OpenCV read back
// (the read-back itself is in test_renderer.cpp), and refusal of bad input.
#include "human_friendly_robot/sim/avi_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using hfr::sim::AviWriter;

namespace {

std::vector<unsigned char> slurp(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

uint32_t u32At(const std::vector<unsigned char>& b, size_t pos)
{
  return b[pos] | (b[pos + 1] << 8) | (b[pos + 2] << 16) | (static_cast<uint32_t>(b[pos + 3]) << 24);
}

std::string fourccAt(const std::vector<unsigned char>& b, size_t pos)
{
  return std::string(b.begin() + pos, b.begin() + pos + 4);
}

size_t find(const std::vector<unsigned char>& b, const std::string& tag)
{
  for (size_t i = 0; i + 4 <= b.size(); ++i)
    if (fourccAt(b, i) == tag) return i;
  return std::string::npos;
}

}  // namespace

TEST(AviWriter, WritesRiffWithFrameCountsAndAnIndex)
{
  const std::string file = testing::TempDir() + "hfr_avi_writer.avi";
  AviWriter w;
  ASSERT_TRUE(w.open(file, 64, 48, 20.0));
  // Not real JPEG data: the container does not look inside; odd sizes are padded.
  const std::vector<unsigned char> a(101, 0xab), b(200, 0xcd);
  ASSERT_TRUE(w.write(a));
  ASSERT_TRUE(w.write(b));
  ASSERT_TRUE(w.write(a));
  EXPECT_EQ(w.frames(), 3u);
  ASSERT_TRUE(w.close());
  EXPECT_FALSE(w.isOpen());

  const std::vector<unsigned char> f = slurp(file);
  ASSERT_GT(f.size(), 12u);
  EXPECT_EQ(fourccAt(f, 0), "RIFF");
  EXPECT_EQ(u32At(f, 4), f.size() - 8);
  EXPECT_EQ(fourccAt(f, 8), "AVI ");
  const size_t avih = find(f, "avih");
  ASSERT_NE(avih, std::string::npos);
  EXPECT_EQ(u32At(f, avih + 8), 50000u);     // microseconds per frame
  EXPECT_EQ(u32At(f, avih + 8 + 16), 3u);    // total frames
  EXPECT_EQ(u32At(f, avih + 8 + 28), 200u);  // largest frame
  EXPECT_EQ(u32At(f, avih + 8 + 32), 64u);
  EXPECT_EQ(u32At(f, avih + 8 + 36), 48u);
  const size_t strh = find(f, "strh");
  ASSERT_NE(strh, std::string::npos);
  EXPECT_EQ(fourccAt(f, strh + 8), "vids");
  EXPECT_EQ(fourccAt(f, strh + 12), "MJPG");
  EXPECT_EQ(u32At(f, strh + 8 + 32), 3u);  // stream length
  const size_t movi = find(f, "movi");
  const size_t idx1 = find(f, "idx1");
  ASSERT_NE(movi, std::string::npos);
  ASSERT_NE(idx1, std::string::npos);
  EXPECT_EQ(u32At(f, movi - 4), idx1 - movi);  // LIST size covers 'movi' and the chunks
  ASSERT_EQ(u32At(f, idx1 + 4), 3u * 16u);
  const uint32_t sizes[] = {101, 200, 101};
  for (int i = 0; i < 3; ++i)
  {
    const size_t e = idx1 + 8 + 16 * i;
    EXPECT_EQ(fourccAt(f, e), "00dc");
    const size_t chunk = movi + u32At(f, e + 8);  // offsets count from the 'movi' fourcc
    EXPECT_EQ(fourccAt(f, chunk), "00dc") << "frame " << i;
    EXPECT_EQ(u32At(f, chunk + 4), sizes[i]);
    EXPECT_EQ(u32At(f, e + 12), sizes[i]);
    EXPECT_EQ(f[chunk + 8], i == 1 ? 0xcd : 0xab);
  }
  std::remove(file.c_str());
}

TEST(AviWriter, RefusesBadArgumentsAndWritesWhenClosed)
{
  AviWriter w;
  const std::string file = testing::TempDir() + "hfr_avi_bad.avi";
  EXPECT_FALSE(w.write({1, 2, 3})) << "nothing open";
  EXPECT_FALSE(w.open(file, 0, 48, 20.0));
  EXPECT_FALSE(w.open(file, 64, 70000, 20.0));
  EXPECT_FALSE(w.open(file, 64, 48, 0.0));
  EXPECT_FALSE(w.open(file, 64, 48, std::nan("")));
  EXPECT_FALSE(w.open("/nonexistent/dir/x.avi", 64, 48, 20.0));
  EXPECT_FALSE(w.isOpen());
  ASSERT_TRUE(w.open(file, 64, 48, 20.0));
  EXPECT_FALSE(w.write({})) << "an empty frame is refused";
  EXPECT_TRUE(w.isOpen()) << "and does not close the file";
  EXPECT_TRUE(w.close());
  EXPECT_FALSE(w.close()) << "closed twice";
  EXPECT_FALSE(w.write({1}));
  std::remove(file.c_str());
}
