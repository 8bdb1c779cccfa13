// Reading and atomic writing of whole files (io/file_access.h): contents
// round-trip, refusals name the path and the reason, a failed write leaves
// the target and its folder as they were, permissions are kept.
#include "cdsp/io/file_access.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "cdsp/io/io_errors.h"

namespace cdsp {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder for one test, removed after it.
class FileAccess : public testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("cdsp_file_access_" +
               std::string(testing::UnitTest::GetInstance()
                               ->current_test_info()
                               ->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    fs::permissions(folder_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(folder_);
  }
  std::string Path(const std::string& name) const {
    return (folder_ / name).string();
  }
  int Entries() const {
    return static_cast<int>(std::distance(fs::directory_iterator(folder_),
                                          fs::directory_iterator()));
  }
  fs::path folder_;
};

// The message of the IoError `write` throws; "" when it throws none.
template <typename Write>
std::string IoErrorOf(Write write) {
  try {
    write();
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST_F(FileAccess, ContentRoundTripsWithNulBytesAndReplacesTheOldFile) {
  const std::string path = Path("mesh.bin");
  std::string content(100000, 'x');
  content[5] = '\0';
  content.back() = '\n';
  WriteFileAtomically(path, content);
  EXPECT_EQ(ReadFileContent(path), content);
  WriteFileAtomically(path, "short");
  EXPECT_EQ(ReadFileContent(path), "short");
  WriteFileAtomically(path, "");
  EXPECT_EQ(ReadFileContent(path), "");
  EXPECT_EQ(Entries(), 1);  // no temporary file left beside it
}

TEST_F(FileAccess, ReadingRefusesMissingFilesAndFoldersByName) {
  const std::string missing = Path("missing.off");
  const std::string message = IoErrorOf([&] { ReadFileContent(missing); });
  EXPECT_NE(message.find(missing), std::string::npos) << message;
  EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
  const std::string folder = IoErrorOf([&] { ReadFileContent(Path("")); });
  EXPECT_NE(folder.find("cannot read"), std::string::npos) << folder;
}

TEST_F(FileAccess, AFailedWriteTouchesNothing) {
  const std::string kept = Path("kept.off");
  WriteFileAtomically(kept, "before");
  // A folder in the way of the second file: neither is written.
  fs::create_directories(Path("taken"));
  const std::string message = IoErrorOf([&] {
    WriteFilesAtomically({{kept, "after"}, {Path("taken"), "x"}});
  });
  EXPECT_NE(message.find("not a regular file"), std::string::npos) << message;
  EXPECT_EQ(ReadFileContent(kept), "before");
  EXPECT_EQ(Entries(), 2);  // kept.off and taken/, no temporary file
  // A folder that does not exist.
  const std::string nowhere = Path("no/such/folder/out.off");
  EXPECT_NE(IoErrorOf([&] { WriteFileAtomically(nowhere, "x"); })
                .find(nowhere),
            std::string::npos);
  EXPECT_FALSE(fs::exists(nowhere));
}

TEST_F(FileAccess, AnExistingFileKeepsItsPermissions) {
  const std::string path = Path("report.json");
  WriteFileAtomically(path, "{}");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write |
                            fs::perms::group_read);
  WriteFileAtomically(path, "{\"sigma\": 1}");
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write |
                fs::perms::group_read);
}

TEST_F(FileAccess, WritableLocationsAreCheckedBeforeTheWork) {
  EXPECT_NO_THROW(RequireWritableLocation(Path("out.off")));
  EXPECT_NO_THROW(RequireWritableFolder(folder_.string()));
  EXPECT_THROW(RequireWritableLocation(Path("none/out.off")), IoError);
  WriteFileAtomically(Path("file"), "x");
  EXPECT_THROW(RequireWritableFolder(Path("file")), IoError);
  EXPECT_THROW(RequireWritableLocation(Path("file/out.off")), IoError);
}

}  // namespace
}  // namespace cdsp
