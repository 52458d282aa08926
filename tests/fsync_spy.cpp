// An LD_PRELOAD library for the durability test: appends "rename NEW" for every rename and
// "fsync DIR" for every fsync of a directory to the file FSYNC_SPY_LOG names, in the order
// they happen, then lets the real call run.
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

void log_line(const std::string& line) {
  const char* log = std::getenv("FSYNC_SPY_LOG");
  if (log == nullptr) return;
  const int out = open(log, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (out < 0) return;
  const std::string text = line + "\n";
  (void)!write(out, text.data(), text.size());  // one write: whole lines from every thread
  close(out);
}

}  // namespace

extern "C" int fsync(int fd) {
  using Fsync = int (*)(int);
  static const auto real = reinterpret_cast<Fsync>(dlsym(RTLD_NEXT, "fsync"));
  struct stat info {};
  if (fstat(fd, &info) == 0 && S_ISDIR(info.st_mode)) {
    char path[PATH_MAX];
    const std::string link = "/proc/self/fd/" + std::to_string(fd);
    const ssize_t n = readlink(link.c_str(), path, sizeof path);
    if (n > 0) log_line("fsync " + std::string(path, static_cast<std::size_t>(n)));
  }
  return real(fd);
}

extern "C" int rename(const char* from, const char* to) {
  using Rename = int (*)(const char*, const char*);
  static const auto real = reinterpret_cast<Rename>(dlsym(RTLD_NEXT, "rename"));
  const int result = real(from, to);
  if (result == 0) log_line("rename " + std::string(to));
  return result;
}
