#include "scene/isolated_import.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "util/error.h"

#if defined(__SANITIZE_ADDRESS__)
#define OCCAM_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OCCAM_SANITIZER 1
#endif
#endif
#if OCCAM_SANITIZER
#include <sanitizer/common_interface_defs.h>
#endif

namespace occam {
namespace {

// The child's answer, as bytes: a tag, then the mesh or the message.
class Writer {
 public:
  void bytes(const void* p, size_t n) { out_.append(static_cast<const char*>(p), n); }
  void size(uint64_t n) { bytes(&n, sizeof n); }
  void text(const std::string& s) {
    size(s.size());
    bytes(s.data(), s.size());
  }
  const std::string& str() const { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  void bytes(void* p, size_t n) {
    if (n > in_.size() - at_) throw Error("mesh import: the child's answer is cut short");
    std::memcpy(p, in_.data() + at_, n);
    at_ += n;
  }
  uint64_t size() {
    uint64_t n = 0;
    bytes(&n, sizeof n);
    return n;
  }
  // A count of `elem`-byte items that must fit in what is left.
  uint64_t count(size_t elem) {
    const uint64_t n = size();
    if (n > (in_.size() - at_) / elem) throw Error("mesh import: the child's answer is cut short");
    return n;
  }
  std::string text() {
    const uint64_t n = size();
    if (n > in_.size() - at_) throw Error("mesh import: the child's answer is cut short");
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }

 private:
  const std::string& in_;
  size_t at_ = 0;
};

// 3/4 of the machine's memory, or OCCAM_MESH_MEMORY_MIB.
double memory_limit_mib() {
  if (const char* v = std::getenv("OCCAM_MESH_MEMORY_MIB")) return std::atof(v);
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? 0.75 * double(pages) * double(page) / double(1 << 20) : 8192.0;
}

double resident_mib(pid_t pid) {
  std::ifstream statm("/proc/" + std::to_string(pid) + "/statm");
  double size = 0, resident = 0;
  statm >> size >> resident;
  return resident * double(::sysconf(_SC_PAGESIZE)) / double(1 << 20);
}

void write_all(int fd, const std::string& data) {
  for (size_t done = 0; done < data.size();) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += size_t(n);
  }
}

// In the child, the address space it may add and the limit that holds it there, for its messages
// (import_budget_note): its budget, or the RLIMIT_AS it inherited where that is lower. Zero room
// (no note) in the parent and where nothing limits it.
uint64_t child_room = 0;
uint64_t child_inherited_limit = 0;  // 0: the budget binds

// Virtual memory this process holds now (what a child inherits), in bytes.
uint64_t address_space_in_use() {
  std::ifstream statm("/proc/self/statm");
  uint64_t pages = 0;
  statm >> pages;
  return pages * uint64_t(::sysconf(_SC_PAGESIZE));
}

// Lowers the soft RLIMIT_AS to what the child holds plus `budget`, never raising it.
void limit_address_space(uint64_t in_use, uint64_t budget) {
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0) return;
  const rlim_t wanted = rlim_t(in_use + budget);
  if (budget > 0 && (limit.rlim_cur == RLIM_INFINITY || wanted < limit.rlim_cur)) {
    limit.rlim_cur = wanted;  // below the soft limit, so below the hard one
    if (::setrlimit(RLIMIT_AS, &limit) == 0) child_room = budget;
  } else if (limit.rlim_cur != RLIM_INFINITY) {
    child_room = limit.rlim_cur > in_use ? uint64_t(limit.rlim_cur) - in_use : 0;
    child_inherited_limit = limit.rlim_cur;
  }
}

[[noreturn]] void run_child(int fd,
                            const std::function<TriangleMesh(std::vector<std::string>&)>& import) {
  // Die plainly: the parent names the file. Handlers inherited from a sanitizer or a fuzzer
  // would report the child's crash as the parent's.
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::signal(sig, SIG_DFL);
#if OCCAM_SANITIZER
  __sanitizer_set_death_callback(nullptr);
#endif
  if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) ::dup2(null, STDERR_FILENO);
  Writer w;
  try {
    std::vector<std::string> warnings;
    const TriangleMesh mesh = import(warnings);
    w.bytes("M", 1);
    w.text(mesh.name);
    w.size(mesh.positions.size());
    w.bytes(mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
    w.size(mesh.triangles.size());
    w.bytes(mesh.triangles.data(), mesh.triangles.size() * sizeof(glm::uvec3));
    w.size(warnings.size());
    for (const std::string& s : warnings) w.text(s);
  } catch (const Error& e) {
    w = Writer();
    w.bytes("E", 1);
    w.text(e.what());
  } catch (const std::bad_alloc&) {
    w = Writer();
    w.bytes("E", 1);
    const std::string budget = import_budget_note();
    w.text(budget.empty() ? "the mesh reader ran out of memory on this file"
                          : "the mesh reader ran out of memory on this file, past its " + budget);
  } catch (const std::exception& e) {
    w = Writer();
    w.bytes("E", 1);
    w.text(fmt::format("the mesh reader failed: {}", e.what()));
  }
  write_all(fd, w.str());
  ::_exit(0);
}

}  // namespace

std::string import_budget_note() {
  if (child_room == 0 && child_inherited_limit == 0) return "";
  if (child_inherited_limit > 0)
    return fmt::format(
        "{} MiB of address space left under the limit it inherited (RLIMIT_AS, {} MiB in all; "
        "`ulimit -v` raises it)",
        child_room >> 20, child_inherited_limit >> 20);
  return fmt::format("{} MiB of address space, which scene.import_memory raises", child_room >> 20);
}

namespace {

// The child's whole answer, read while watching its time and memory: a reader that hangs or
// grows without bound is killed, whatever it was built with. Returns why it was killed, or "".
std::string read_watching(int fd, pid_t pid, const ImportLimits& limits, std::string& answer) {
  int time_limit_s = limits.time_s;
  if (const char* v = std::getenv("OCCAM_MESH_TIME_LIMIT_S")) time_limit_s = std::atoi(v);
  const auto start = std::chrono::steady_clock::now();
  const double limit_mib = memory_limit_mib();
  char buffer[1 << 16];
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, 100);
    if (ready > 0) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return "";
      answer.append(buffer, size_t(n));
      continue;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string over;
    if (seconds > time_limit_s)
      over = fmt::format("took over {} s", time_limit_s);
    else if (resident_mib(pid) > limit_mib)
      over = fmt::format("used over {:.0f} MiB of memory", limit_mib);
    if (!over.empty()) {
      ::kill(pid, SIGKILL);
      return over;
    }
  }
}

// Throws where the child was killed, crashed or failed; otherwise the child wrote an answer.
void check_child_ended_well(const std::string& label, const std::string& over, int status,
                            const std::string& answer) {
  if (!over.empty())
    throw Error(SourceLocation{label}, fmt::format("the mesh reader (assimp) {} on this file; "
                                                   "expected a well-formed mesh file",
                                                   over));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    throw Error(SourceLocation{label}, fmt::format("the mesh reader (assimp) crashed on this "
                                                   "file ({}); expected a well-formed mesh file",
                                                   strsignal(sig)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || answer.empty())
    throw Error(SourceLocation{label},
                fmt::format("the mesh reader (assimp) failed on this file (exit status {}, out "
                            "of memory or a sanitizer report); expected a well-formed mesh file",
                            WIFEXITED(status) ? WEXITSTATUS(status) : -1));
}

TriangleMesh mesh_from_answer(const std::string& answer, std::vector<std::string>* warnings) {
  Reader r(answer);
  char tag = 0;
  r.bytes(&tag, 1);
  if (tag == 'E') throw Error(r.text());  // already located by the reader
  TriangleMesh mesh;
  mesh.name = r.text();
  mesh.positions.resize(r.count(sizeof(glm::vec3)));
  r.bytes(mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  mesh.triangles.resize(r.count(sizeof(glm::uvec3)));
  r.bytes(mesh.triangles.data(), mesh.triangles.size() * sizeof(glm::uvec3));
  const uint64_t n = r.size();
  for (uint64_t i = 0; i < n; ++i) {
    std::string w = r.text();
    if (warnings) warnings->push_back(std::move(w));
  }
  return mesh;
}

}  // namespace

TriangleMesh import_isolated(const std::string& label,
                             const std::function<TriangleMesh(std::vector<std::string>&)>& import,
                             std::vector<std::string>* warnings, const ImportLimits& limits) {
  const uint64_t in_use = address_space_in_use();  // read here: the child only calls setrlimit
  int fds[2];
  if (::pipe(fds) != 0) throw Error(SourceLocation{label}, "cannot start the mesh reader (pipe)");
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error(SourceLocation{label}, "cannot start the mesh reader (fork)");
  }
  if (pid == 0) {
    ::close(fds[0]);
    limit_address_space(in_use, limits.address_space_budget);
    run_child(fds[1], import);
  }
  ::close(fds[1]);
  std::string answer;
  const std::string over = read_watching(fds[0], pid, limits, answer);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  check_child_ended_well(label, over, status, answer);
  return mesh_from_answer(answer, warnings);
}

}  // namespace occam
