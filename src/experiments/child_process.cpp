#include "terranav/experiments/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

namespace terranav {

namespace {

// In a fresh child: die with the parent, and at once if it is already gone (it may have died
// between fork and prctl, which then would not fire).
void dieWithParent(pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) _exit(5);
}

void writeAll(int fd, const std::string& text) {
  for (std::size_t sent = 0; sent < text.size();) {
    const ssize_t n = ::write(fd, text.data() + sent, text.size() - sent);
    if (n <= 0) _exit(4);
    sent += static_cast<std::size_t>(n);
  }
}

std::string describeStatus(int status) {
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  if (WEXITSTATUS(status) != 0) return "exit code " + std::to_string(WEXITSTATUS(status));
  return "";
}

}  // namespace

std::string oneLine(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (std::size_t i = 0; i < message.size(); ++i) {
    const char c = message[i];
    if (c == '\r') continue;
    if (c == '\n') {
      // Drop trailing newlines; join inner ones.
      if (message.find_first_not_of("\r\n", i) != std::string::npos) out += "; ";
      while (i + 1 < message.size() && (message[i + 1] == '\n' || message[i + 1] == '\r')) ++i;
      continue;
    }
    out += c;
  }
  return out;
}

ChildOutcome runInChildProcess(const std::function<std::string()>& work) {
  ChildOutcome outcome;
  int fds[2];
  if (::pipe(fds) != 0) {
    outcome.failure = "cannot create a pipe";
    return outcome;
  }
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    outcome.failure = "fork failed";
    return outcome;
  }
  if (pid == 0) {
    dieWithParent(parent);
    ::close(fds[0]);
    std::string text;
    try {
      text = work();
    } catch (const std::exception& e) {
      std::cerr << "terranav: " << oneLine(e.what()) << std::endl;
      _exit(3);
    }
    writeAll(fds[1], text);
    _exit(0);
  }
  ::close(fds[1]);
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
    outcome.output.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid)
    outcome.failure = "lost its process";
  else
    outcome.failure = describeStatus(status);
  return outcome;
}

int runProgram(const std::vector<std::string>& argv, const std::string& output_file) {
  if (argv.empty()) return 127;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // fork and exec rather than posix_spawn: only a forked child can set its death signal, which
  // survives the exec.
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    dieWithParent(parent);
    const int fd = ::open(output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0 || ::dup2(fd, STDOUT_FILENO) < 0 || ::dup2(fd, STDERR_FILENO) < 0) _exit(127);
    ::execvp(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return 127;
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
}

void abortIfRequestedFor(const std::string& planner) {
  const char* name = std::getenv("TERRANAV_ABORT_IN_PLANNER");
  if (name && planner == name) std::abort();
}

}  // namespace terranav
