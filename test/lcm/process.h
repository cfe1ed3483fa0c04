/// @file process.h
/// Child processes for the LCM tests (posix_spawn, no shell).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace hfr::test {

/// A spawned child; killed (SIGTERM, then SIGKILL) and reaped on destruction.
class Child
{
public:
  /// @param argv         program and arguments (argv[0] is looked up on PATH)
  /// @param stdout_file  where stdout and stderr go ("" = inherit)
  /// @param env          extra NAME=VALUE entries added to the environment
  /// @param keep_fd      a descriptor the child inherits (-1 = none)
  Child(const std::vector<std::string>& argv, const std::string& stdout_file = "",
        const std::vector<std::string>& env = {}, int keep_fd = -1);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  bool started() const { return pid_ > 0; }
  /// Waits up to @p timeout_s; returns the exit status, or -1 on timeout/signal.
  int wait(double timeout_s);
  /// SIGTERM, then SIGKILL after 2 s; returns like wait().
  int stop();

private:
  pid_t pid_ = -1;
  int status_ = -1;
};

/// Runs a command to completion; returns its exit status (-1 on failure).
int run(const std::vector<std::string>& argv, const std::string& output_file = "", double timeout_s = 60.0);

/// Whole contents of a file ("" if unreadable).
std::string readFile(const std::string& path);

/// A fresh temporary folder.
std::string makeTempDir();

}  // namespace hfr::test
