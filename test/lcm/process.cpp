#include "process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace hfr::test {

Child::Child(const std::vector<std::string>& argv, const std::string& stdout_file,
             const std::vector<std::string>& env, int keep_fd)
{
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) env_strings.emplace_back(*e);
  for (const auto& e : env) env_strings.push_back(e);
  std::vector<char*> envp;
  for (auto& e : env_strings) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!stdout_file.empty())
  {
    posix_spawn_file_actions_addopen(&actions, 1, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  if (keep_fd >= 0)
  {
    // Clear FD_CLOEXEC in the child only.
    posix_spawn_file_actions_adddup2(&actions, keep_fd, keep_fd);
  }
  pid_t pid = -1;
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), envp.data()) == 0) pid_ = pid;
  posix_spawn_file_actions_destroy(&actions);
}

Child::~Child()
{
  if (pid_ > 0) stop();
}

int Child::wait(double timeout_s)
{
  if (pid_ <= 0) return status_;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline)
  {
    int st = 0;
    const pid_t r = waitpid(pid_, &st, WNOHANG);
    if (r == pid_)
    {
      pid_ = -1;
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      return status_;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return -1;
}

int Child::stop()
{
  if (pid_ <= 0) return status_;
  kill(pid_, SIGTERM);
  if (wait(2.0) != -1 || pid_ <= 0) return status_;
  kill(pid_, SIGKILL);
  return wait(2.0);
}

int run(const std::vector<std::string>& argv, const std::string& output_file, double timeout_s)
{
  Child c(argv, output_file);
  if (!c.started()) return -1;
  const int st = c.wait(timeout_s);
  return st;
}

std::string readFile(const std::string& path)
{
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string makeTempDir()
{
  char templ[] = "/tmp/hfr_test_XXXXXX";
  const char* d = mkdtemp(templ);
  return d ? d : "";
}

}  // namespace hfr::test
