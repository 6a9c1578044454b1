#include "file_listing.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

const FileFilter kModels{"glTF", {".gltf", ".glb"}};
const FileFilter kAll{"All files", {}};

// A temp folder of its own per test, removed after.
class Folder : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() / ("lightlab_listing_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(m_dir / "locked", fs::perms::owner_all, ec);
    fs::remove_all(m_dir, ec);
  }
  void file(const std::string& name) { std::ofstream(m_dir / name) << "x"; }
  void folder(const std::string& name) { fs::create_directories(m_dir / name); }
  static std::vector<std::string> names(const FolderListing& l) {
    std::vector<std::string> out;
    for (const FolderEntry& e : l.entries) out.push_back(e.folder ? e.name + "/" : e.name);
    return out;
  }
  fs::path m_dir;
};

TEST(FileFilter, MatchesTheExtensionsIgnoringCase) {
  EXPECT_TRUE(matchesFilter("duck.glb", kModels));
  EXPECT_TRUE(matchesFilter("Duck.GLTF", kModels));
  EXPECT_FALSE(matchesFilter("duck.gltf.bak", kModels));
  EXPECT_FALSE(matchesFilter("duck.bin", kModels));
  EXPECT_FALSE(matchesFilter("glb", kModels));
  EXPECT_FALSE(matchesFilter(".glb", kModels));  // a hidden file's name, not a model
  EXPECT_TRUE(matchesFilter("anything", kAll));
  const FileFilter setups{"setups", {".json", ".png"}};
  EXPECT_TRUE(matchesFilter("light.json", setups));
  EXPECT_TRUE(matchesFilter("shot_001.PNG", setups));
  EXPECT_FALSE(matchesFilter("light.jsonl", setups));
}

TEST(FileListing, FoldersFirstThenFilesEachSortedIgnoringCase) {
  EXPECT_TRUE(entryBefore({"zeta", true}, {"alpha", false}));
  EXPECT_TRUE(entryBefore({"Beta", false}, {"gamma", false}));
  EXPECT_TRUE(entryBefore({"alpha", false}, {"Beta", false}));
  EXPECT_TRUE(entryBefore({"A", false}, {"a", false}));  // ties by the bytes: a strict order
  EXPECT_FALSE(entryBefore({"a", false}, {"A", false}));
  EXPECT_FALSE(entryBefore({"x", false}, {"x", false}));
}

TEST_F(Folder, ListsFoldersFirstSortedWithHiddenAndFilteredOut) {
  for (const char* f : {"b.glb", "A.gltf", "c.bin", "notes.txt", ".hidden.glb", "Z.GLB"}) file(f);
  for (const char* d : {"models", "Assets", ".git", "x.glb.d"}) folder(d);
  const FolderListing l = listFolder(m_dir, kModels);
  EXPECT_TRUE(l.error.empty()) << l.error;
  EXPECT_EQ(l.folder, absoluteFolder(m_dir));
  // Folders are listed whatever their name; only files are filtered.
  EXPECT_EQ(names(l),
            (std::vector<std::string>{"Assets/", "models/", "x.glb.d/", "A.gltf", "b.glb", "Z.GLB"}));
  const FolderListing all = listFolder(m_dir, kAll, true);
  EXPECT_EQ(names(all), (std::vector<std::string>{".git/", "Assets/", "models/", "x.glb.d/", ".hidden.glb",
                                                  "A.gltf", "b.glb", "c.bin", "notes.txt", "Z.GLB"}));
}

TEST_F(Folder, ALinkIsWhatItPointsToAndABrokenOneAFile) {
  folder("real");
  fs::create_directory_symlink(m_dir / "real", m_dir / "link");
  fs::create_symlink(m_dir / "nowhere.glb", m_dir / "broken.glb");
  const FolderListing l = listFolder(m_dir, kModels);
  EXPECT_EQ(names(l), (std::vector<std::string>{"link/", "real/", "broken.glb"}));
}

TEST_F(Folder, AnUnreadableOrMissingFolderIsAMessageNotAnEntry) {
  const FolderListing missing = listFolder(m_dir / "gone", kAll);
  EXPECT_TRUE(missing.entries.empty());
  EXPECT_NE(missing.error.find("gone"), std::string::npos) << missing.error;
  folder("locked");
  std::ofstream(m_dir / "locked" / "inside.glb") << "x";
  fs::permissions(m_dir / "locked", fs::perms::none);
  const FolderListing locked = listFolder(m_dir / "locked", kAll);
  if (::geteuid() != 0) {  // root reads any folder
    EXPECT_TRUE(locked.entries.empty());
    EXPECT_NE(locked.error.find("locked"), std::string::npos) << locked.error;
  }
}

TEST(FolderPaths, ParentHomeAndAbsolute) {
  EXPECT_EQ(parentFolder("/a/b/c"), fs::path("/a/b"));
  EXPECT_EQ(parentFolder("/a/b/c/"), fs::path("/a/b"));
  EXPECT_EQ(parentFolder("/a/./b/../c"), fs::path("/a"));
  EXPECT_EQ(parentFolder("/"), fs::path("/"));
  EXPECT_EQ(absoluteFolder("light.json"), fs::current_path() / "light.json");
  const char* home = std::getenv("HOME");
  if (home && *home) {
    EXPECT_EQ(homeFolder(), absoluteFolder(home));
  }
}

TEST_F(Folder, ATypedPathIsReadAgainstTheFolderAndAFolderIsToldApart) {
  folder("sub");
  const TypedPath rel = resolveTypedPath("sub/../light.json", m_dir);
  EXPECT_EQ(rel.path, absoluteFolder(m_dir) / "light.json");
  EXPECT_FALSE(rel.isFolder);
  const TypedPath sub = resolveTypedPath("sub", m_dir);
  EXPECT_TRUE(sub.isFolder);
  EXPECT_EQ(sub.path, absoluteFolder(m_dir) / "sub");
  const TypedPath abs = resolveTypedPath("/tmp", m_dir);
  EXPECT_EQ(abs.path, absoluteFolder(fs::path("/tmp")));
  const char* home = std::getenv("HOME");
  if (home && *home) {
    EXPECT_EQ(resolveTypedPath("~/x.glb", m_dir).path, homeFolder() / "x.glb");
  }
}

}  // namespace
}  // namespace lightlab
