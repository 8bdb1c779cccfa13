#ifndef CDSP_IO_FILE_ACCESS_H_
#define CDSP_IO_FILE_ACCESS_H_

#include <string>
#include <string_view>
#include <vector>

namespace cdsp {

/// The whole content of the file at `path`, opened read-only. Throws IoError
/// naming the path and the reason (missing, a folder, no permission).
std::string ReadFileContent(const std::string& path);

/// Writes `content` to `path` atomically: into a temporary file in the same
/// folder, flushed to disk, then renamed over `path`. On failure the
/// temporary file is removed, `path` is untouched, and IoError is thrown.
/// A new file gets the usual permissions (0666 less the umask); an existing
/// file keeps its own.
void WriteFileAtomically(const std::string& path, std::string_view content);

/// Throws IoError unless a file can be created at `path`: its folder (the
/// current one for a bare name) exists, is a folder, and is writable. For
/// programs to refuse a bad output path before their work, not after.
void RequireWritableLocation(const std::string& path);

/// Throws IoError unless `folder` exists, is a folder, and is writable.
void RequireWritableFolder(const std::string& folder);

/// A file to write: its path and all of its bytes.
struct FileContent {
  std::string path;
  std::string content;
};

/// Writes several files as one: each goes to a temporary file beside its
/// target, and only when every one is complete are they renamed into place.
/// On failure no temporary file is left and no target has been touched
/// (short of a rename itself failing midway, which a full disk or a missing
/// folder does not cause).
void WriteFilesAtomically(const std::vector<FileContent>& files);

}  // namespace cdsp

#endif  // CDSP_IO_FILE_ACCESS_H_
