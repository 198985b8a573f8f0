#include "hycar/core/bounded_read.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <mrpt/core/aligned_allocator.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>
#include <stdexcept>

#include "hycar/core/input_error.h"

// Defined by AddressSanitizer builds only (tests/sanitize/throwing_new.cpp), where RLIMIT_AS does
// not bound the small blocks ASan's allocator serves from the address space it reserved at start:
// there the cap also bounds the growth of the live heap.
extern "C" void hycar_sanitizer_cap_heap(std::size_t growth_bytes) __attribute__((weak));

namespace hycar {
namespace {

// What the child sends back through the pipe: one of these bytes, then its payload.
enum class Answer : char {
  Result = 'R',      // payload: what `read` returned
  InputError = 'I',  // payload: the InputError as JSON
  OverCap = 'M',     // no payload
  Failure = 'F',     // payload: the exception's message
};

// Set in the child by the new-handler: libraries that catch std::bad_alloc and report a failure
// of their own (assimp turns it into "cannot read") would otherwise hide that the cap was hit.
bool allocation_failed = false;

void note_failed_allocation() {
  allocation_failed = true;
  std::set_new_handler(nullptr);
  throw std::bad_alloc();
}

// The address space the process maps now (the first field of /proc/self/statm, in pages):
// libraries, thread stacks and the heap, which the child inherits before it reads anything.
rlim_t address_space_in_use() {
  std::ifstream statm("/proc/self/statm");
  unsigned long long pages = 0;
  statm >> pages;
  return static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
}

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string read_all(int fd) {
  std::string bytes;
  char buf[65536];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return bytes;
    bytes.append(buf, static_cast<std::size_t>(n));
  }
}

std::string error_json(const InputError& e) {
  const InputLocation& w = e.where();
  return nlohmann::json{{"file", w.file}, {"section", w.section}, {"key", w.key},
                        {"line", w.line}, {"entity", w.entity},   {"problem", e.problem()}}
      // A library's message may quote the file's bytes, which need not be UTF-8.
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

InputError error_from_json(const std::string& text) {
  const auto j = nlohmann::json::parse(text);
  return InputError({.file = j.at("file"),
                     .section = j.at("section"),
                     .key = j.at("key"),
                     .line = j.at("line"),
                     .entity = j.at("entity")},
                    j.at("problem").get<std::string>());
}

// The child's whole life: the cap, the read, the answer, and _exit, which skips the atexit
// handlers and stream flushes that belong to the parent. Besides the standard streams only `fd`
// stays open, so that a sibling child forked meanwhile by another thread does not hold this
// pipe open (its parent would wait for this child too), nor this one its.
[[noreturn]] void child(int fd, const MemoryCap& cap, const std::function<std::string()>& read) {
  ::close_range(3, static_cast<unsigned>(fd) - 1, 0);
  ::close_range(static_cast<unsigned>(fd) + 1, ~0U, 0);
  // A crash handler of the parent's (a test framework's, say) would report the child's crash as
  // its own and carry on in the parent's name; the child just dies, and the parent says why.
  for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGXCPU})
    std::signal(sig, SIG_DFL);
  const rlim_t allowed = address_space_in_use() + static_cast<rlim_t>(cap.mib * 1024.0 * 1024.0);
  const rlimit limit{allowed, allowed};
  // SIGXCPU at the soft limit; the hard one, a second later, kills a reader that ignores it.
  const auto cpu = static_cast<rlim_t>(std::ceil(std::max(cap.cpu_seconds, 1.0)));
  const rlimit cpu_limit{cpu, cpu + 1};
  if (::setrlimit(RLIMIT_AS, &limit) != 0 || ::setrlimit(RLIMIT_CPU, &cpu_limit) != 0)
    ::_exit(1);
  if (hycar_sanitizer_cap_heap)
    hycar_sanitizer_cap_heap(static_cast<std::size_t>(cap.mib * 1024.0 * 1024.0));
  allocation_failed = false;  // a failure of the parent's, outside any cap, is not this read's
  std::set_new_handler(note_failed_allocation);
  Answer answer = Answer::Failure;
  std::string payload;
  // Nothing may leave this function but _exit: an exception escaping it would carry on in the
  // child as if it were the caller (a test run went on in the child, under the cap, once).
  try {
    try {
      payload = read();
      answer = Answer::Result;
    } catch (const InputError& e) {
      answer = Answer::InputError;
      payload = error_json(e);
    } catch (const std::bad_alloc&) {
      answer = Answer::OverCap;
    } catch (const std::exception& e) {
      payload = e.what();
    } catch (...) {
      payload = "unknown exception";
    }
  } catch (...) {
    answer = Answer::Failure;
    payload = "the reader's error could not be passed on";
  }
  // A reader that caught the failed allocation may have returned a partial result or blamed the
  // file for it; either way the cap is what stopped it.
  if (allocation_failed) {
    answer = Answer::OverCap;
    payload.clear();
  }
  const char tag = static_cast<char>(answer);
  const bool sent = write_all(fd, &tag, 1) && write_all(fd, payload.data(), payload.size());
  ::_exit(sent ? 0 : 1);
}

std::string mib_text(double mib) {
  std::ostringstream s;
  s << mib;
  return s.str();
}

// Why a child that sent no complete answer ended.
std::string death_of(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    std::string why =
        "its reader was killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
    if (sig == SIGKILL)
      why += "; the system may be out of memory";
    return why;
  }
  return "its reader ended without an answer (exit status " +
         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  }
  return status;
}

}  // namespace

std::string read_within_memory_cap(const std::filesystem::path& file, const MemoryCap& cap,
                                   const std::function<std::string()>& read) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(err));
  }
  if (pid == 0)
    child(fds[1], cap, read);
  ::close(fds[1]);
  std::string answer = read_all(fds[0]);
  ::close(fds[0]);
  const int status = wait_for(pid);

  const InputLocation where{.file = file.string()};
  const bool complete = WIFEXITED(status) && WEXITSTATUS(status) == 0 && !answer.empty();
  if (!complete)
    throw InputError(where, "cannot be read: " + death_of(status));
  const auto tag = static_cast<Answer>(answer[0]);
  answer.erase(0, 1);
  switch (tag) {
    case Answer::Result:
      return answer;
    case Answer::InputError:
      throw error_from_json(answer);
    case Answer::OverCap:
      throw InputError(where, "reading it needs more than the memory cap of " + mib_text(cap.mib) +
                                  " MiB set by " + cap.setting);
    case Answer::Failure:
      throw std::runtime_error(answer);
  }
  throw std::runtime_error("read_within_memory_cap: unknown answer from the reader");
}

}  // namespace hycar

// MRPT allocates its scans and matrices through mrpt::aligned_malloc, which passes a null from
// aligned_alloc on unchecked: a rawlog that declares a 6 GB scan in a few bytes, refused by the
// cap, crashed the reader on the null instead, and was refused as a crash, not as the cap. The
// dynamic linker binds MRPT's calls to this definition, since the executable's symbols come
// first, and it fails as operator new does under the cap (note_failed_allocation). It is the same
// call otherwise, so it costs nothing.
namespace mrpt {
void* aligned_malloc(size_t size, size_t alignment) {
  // As MRPT's own: aligned_alloc wants a multiple of the alignment.
  if (alignment != 0 && size % alignment != 0)
    size = (size / alignment + 1) * alignment;
  void* p = std::aligned_alloc(alignment, size);
  if (!p && size != 0) {
    // MRPT wraps the exception in one of its own; the flag tells the cap what happened.
    hycar::allocation_failed = true;
    throw std::bad_alloc();
  }
  return p;
}
}  // namespace mrpt
