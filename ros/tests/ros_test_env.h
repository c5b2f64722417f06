// For the tests that need a ROS master: a child process started and stopped by the test itself
// (a rosmaster on a free port, or a node), and the environment that points roscpp at it.
#pragma once

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace asip::test {

/// A TCP port on the loopback interface that no one listens on right now.
inline int FreePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof(a);
  int port = -1;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port = ntohs(a.sin_port);
  }
  ::close(s);
  return port;
}

/// Whether something accepts TCP connections on the loopback port.
inline bool Listening(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
  ::close(s);
  return ok;
}

/// A program run in the background; stopped (SIGINT, then SIGKILL after 5 s) and reaped when
/// the object goes, so no test leaves a process behind.
class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (::posix_spawnp(&pid_, args[0], nullptr, nullptr, args.data(), environ) != 0) pid_ = -1;
  }
  ~ChildProcess() { Stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }

  /// Whether the process has ended; its exit status in *status when it has.
  bool Ended(int* status = nullptr) {
    if (pid_ <= 0) return true;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) {
      pid_ = -1;
      status_ = st;
    }
    if (status) *status = status_;
    return pid_ <= 0;
  }

  /// Waits up to timeout_s for the process to end by itself; whether it did.
  bool WaitFor(double timeout_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!Ended()) {
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
  }

  void Stop() {
    if (Ended()) return;
    ::kill(pid_, SIGINT);
    if (WaitFor(5.0)) return;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
};

/// A rosmaster of the test's own on a free port, with ROS_MASTER_URI, ROS_HOSTNAME and the log
/// folder of every process started after it pointed at it and at `log_dir`.
class RosMaster {
 public:
  explicit RosMaster(const std::string& log_dir) : port_(FreePort()) {
    const std::string uri = "http://localhost:" + std::to_string(port_);
    ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
    ::setenv("ROS_HOSTNAME", "localhost", 1);
    ::setenv("ROS_LOG_DIR", log_dir.c_str(), 1);
    ::setenv("ROS_HOME", log_dir.c_str(), 1);
    process_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"rosmaster", "--core", "-p", std::to_string(port_)});
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (process_->started() && !Listening(port_) && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  bool up() const { return Listening(port_); }
  int port() const { return port_; }

 private:
  int port_;
  std::unique_ptr<ChildProcess> process_;
};

}  // namespace asip::test
