#include "util/process.h"

#include <cerrno>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace occam {

ProcessResult run_process(const std::vector<std::string>& argv) {
  ProcessResult r;
  int out[2], err[2], exec_failed[2];
  if (argv.empty() || pipe(out) != 0 || pipe(err) != 0 || pipe(exec_failed) != 0) return r;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    dup2(err[1], STDERR_FILENO);
    close(out[0]);
    close(err[0]);
    close(exec_failed[0]);
    fcntl(exec_failed[1], F_SETFD, FD_CLOEXEC);  // closed by a successful exec
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    const char failed = 1;
    (void)!write(exec_failed[1], &failed, 1);
    _exit(127);
  }
  close(out[1]);
  close(err[1]);
  close(exec_failed[1]);
  if (pid < 0) {
    close(out[0]);
    close(err[0]);
    close(exec_failed[0]);
    return r;
  }
  // Both pipes at once: a child that fills one while we block on the other would hang.
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  for (int open_pipes = 2; open_pipes > 0;) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP))) continue;
      char buffer[4096];
      const ssize_t n = read(fds[k].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[k]->append(buffer, size_t(n));
      } else {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open_pipes;
      }
    }
  }
  char failed = 0;
  r.started = read(exec_failed[0], &failed, 1) != 1;
  close(exec_failed[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

}  // namespace occam
