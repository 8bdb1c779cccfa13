#include "cdsp/io/file_access.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <memory>
#include <string>

#include "cdsp/io/io_errors.h"

namespace cdsp {
namespace {

std::string Reason(int error) { return std::strerror(error); }

// Closes a descriptor and removes the temporary file unless released.
class TemporaryFile {
 public:
  TemporaryFile(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  int Close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }
  void Release() { path_.clear(); }

 private:
  int fd_;
  std::string path_;
};

}  // namespace

std::string ReadFileContent(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(path, "cannot open: " + Reason(errno));
  struct stat info;
  const int stat_error = ::fstat(fd, &info) != 0 ? errno
                         : S_ISDIR(info.st_mode) ? EISDIR
                                                 : 0;
  if (stat_error != 0) {
    const int error = stat_error;
    ::close(fd);
    throw IoError(path, "cannot read: " + Reason(error));
  }
  // Read straight into the string; the size is only a first guess (the
  // file may change while it is read).
  std::string content(static_cast<std::size_t>(info.st_size) + 1, '\0');
  std::size_t size = 0;
  while (true) {
    if (size == content.size()) content.resize(2 * content.size() + 4096);
    const ssize_t n = ::read(fd, content.data() + size, content.size() - size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw IoError(path, "cannot read: " + Reason(error));
    }
    if (n == 0) break;
    size += static_cast<std::size_t>(n);
  }
  content.resize(size);
  ::close(fd);
  return content;
}

namespace {

// Writes `content` into a new temporary file beside `path`, flushed to disk
// and closed, ready to be renamed over `path`.
std::unique_ptr<TemporaryFile> WriteTemporary(const std::string& path,
                                              std::string_view content) {
  struct stat existing;
  const bool exists = ::stat(path.c_str(), &existing) == 0;
  if (exists && !S_ISREG(existing.st_mode)) {
    throw IoError(path, "cannot write: it exists and is not a regular file");
  }
  const std::size_t slash = path.rfind('/');
  const std::string folder =
      slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name =
      slash == std::string::npos ? path : path.substr(slash + 1);
  // O_EXCL with a fresh name per attempt; the kernel applies the umask to
  // the 0666 mode, so no process-wide state is touched.
  static std::atomic<unsigned> counter{0};
  int fd = -1;
  std::string temporary_path;
  for (int attempt = 0; fd < 0; ++attempt) {
    temporary_path = folder + "." + name + ".tmp-" +
                     std::to_string(::getpid()) + "-" +
                     std::to_string(counter++);
    fd = ::open(temporary_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC,
                0666);
    if (fd < 0 && (errno != EEXIST || attempt > 100)) {
      throw IoError(path, "cannot write: " + Reason(errno));
    }
  }
  auto temporary = std::make_unique<TemporaryFile>(fd, temporary_path);
  auto fail = [&](int error) {
    throw IoError(path, "cannot write: " + Reason(error));
  };
  if (exists && ::fchmod(fd, existing.st_mode & 07777) != 0) fail(errno);
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n =
        ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(errno);
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail(errno);
  if (temporary->Close() != 0) fail(errno);
  return temporary;
}

}  // namespace

void WriteFileAtomically(const std::string& path, std::string_view content) {
  WriteFilesAtomically({{path, std::string(content)}});
}

void WriteFilesAtomically(const std::vector<FileContent>& files) {
  std::vector<std::unique_ptr<TemporaryFile>> temporaries;
  for (const FileContent& file : files)
    temporaries.push_back(WriteTemporary(file.path, file.content));
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (::rename(temporaries[i]->path().c_str(), files[i].path.c_str()) != 0) {
      throw IoError(files[i].path, "cannot write: " + Reason(errno));
    }
    temporaries[i]->Release();
  }
}

namespace {
// Why no file can be created in `folder` (an errno value), or 0.
int FolderProblem(const std::string& folder) {
  struct stat status;
  if (::stat(folder.c_str(), &status) != 0) return errno;
  if (!S_ISDIR(status.st_mode)) return ENOTDIR;
  return ::access(folder.c_str(), W_OK) == 0 ? 0 : errno;
}
}  // namespace

void RequireWritableFolder(const std::string& folder) {
  if (const int error = FolderProblem(folder))
    throw IoError(folder, "cannot write there: " + Reason(error));
}

void RequireWritableLocation(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "."
                             : slash == 0               ? "/"
                                                        : path.substr(0, slash);
  if (const int error = FolderProblem(folder))
    throw IoError(path, "cannot write: " + Reason(error));
}

}  // namespace cdsp
