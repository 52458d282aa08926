#include "app/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "core/common/errors.hpp"

namespace otec::app {
namespace {

// The process holding a flock on the inode `inode`, from /proc/locks ("1: FLOCK ADVISORY
// WRITE <pid> <major>:<minor>:<inode> 0 EOF"); 0 when none is listed.
long lock_holder(ino_t inode) {
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    std::istringstream fields(line);
    std::string number, kind, mode, access, device;
    long pid = 0;
    if (!(fields >> number >> kind >> mode >> access >> pid >> device) || kind != "FLOCK") continue;
    const auto colon = device.rfind(':');
    if (colon != std::string::npos && device.substr(colon + 1) == std::to_string(inode)) return pid;
  }
  return 0;
}

// The command line of process `pid`, its arguments joined by spaces ("" if it is gone).
std::string command_line(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && text.back() == '\0') text.pop_back();
  for (char& c : text) c = c == '\0' ? ' ' : c;
  return text;
}

}  // namespace

OutputLock::OutputLock(const std::filesystem::path& dir) {
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw RunError("cannot open " + dir.string() + " to lock it: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int error = errno;
  struct stat info {};
  const long pid = error == EWOULDBLOCK && ::fstat(fd_, &info) == 0 ? lock_holder(info.st_ino) : 0;
  ::close(fd_);
  fd_ = -1;
  if (error != EWOULDBLOCK) throw RunError("cannot lock " + dir.string() + ": " + std::strerror(error));
  const std::string holder =
      pid > 0 ? "PID " + std::to_string(pid) + " (" + command_line(pid) + ")" : "another process";
  throw InputError(dir.string() + " is in use by " + holder +
                   ": one command at a time writes an output directory; wait for it or choose another --out");
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

}  // namespace otec::app
