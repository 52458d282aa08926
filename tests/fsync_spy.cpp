// An LD_PRELOAD library for the durability test: every fsync on a directory appends the
// directory's path to the file named by FSYNC_SPY_LOG, then the real fsync runs.
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int fsync(int fd) {
  using Fsync = int (*)(int);
  static const auto real = reinterpret_cast<Fsync>(dlsym(RTLD_NEXT, "fsync"));
  struct stat info {};
  const char* log = std::getenv("FSYNC_SPY_LOG");
  if (log != nullptr && fstat(fd, &info) == 0 && S_ISDIR(info.st_mode)) {
    char path[PATH_MAX];
    const std::string link = "/proc/self/fd/" + std::to_string(fd);
    const ssize_t n = readlink(link.c_str(), path, sizeof path - 1);
    if (n > 0) {
      path[n] = '\n';
      const int out = open(log, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
      if (out >= 0) {
        (void)!write(out, path, static_cast<std::size_t>(n) + 1);  // one write: whole lines from every thread
        close(out);
      }
    }
  }
  return real(fd);
}
