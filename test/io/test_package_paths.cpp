// Tests of the package directory search (io::packageDirs(), findPackageFile()): the
// environment override, the resolver the ROS layer registers, ROS_PACKAGE_PATH entries, and
// the compiled-in source tree this test binary was built from.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "treward/io/package_paths.h"

namespace fs = std::filesystem;
using treward::io::findPackageFile;
using treward::io::packageDirs;
using treward::io::setPackageDirResolver;

namespace {

// Sets (or unsets, with nullopt) an environment variable for the scope; restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) ::setenv(name, value->c_str(), 1);
    else ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// A fake package tree <tmp>/<sub>/treward with package.xml (named @p name) and one config file.
struct FakePackage {
  fs::path root, pkg;
  explicit FakePackage(const std::string& sub, const std::string& name = "treward") {
    root = fs::temp_directory_path() / ("treward_paths_test_" + std::to_string(::getpid()) + "_" + sub);
    pkg = root / "treward";
    fs::create_directories(pkg / "config" / "tasks");
    std::ofstream(pkg / "package.xml") << "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <name> "
                                       << name << " </name>\n</package>\n";
    std::ofstream(pkg / "config" / "tasks" / "fake_task.yaml") << "selection: {}\n";
  }
  ~FakePackage() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

}  // namespace

TEST(PackagePaths, SourceTreeIsFoundWithoutAnyEnvironment) {
  ScopedEnv a("TREWARD_PACKAGE_DIR", std::nullopt), b("ROS_PACKAGE_PATH", std::nullopt);
  setPackageDirResolver({});
  const std::string f = findPackageFile("config/tasks/hopper.yaml");
  ASSERT_FALSE(f.empty()) << treward::io::packageSearchDescription();
  EXPECT_TRUE(fs::equivalent(f, fs::path(TREWARD_TEST_DIR) / ".." / "config" / "tasks" / "hopper.yaml")) << f;
  EXPECT_EQ(findPackageFile("config/tasks/no_such_task.yaml"), "");
}

TEST(PackagePaths, EnvironmentOverrideComesFirst) {
  FakePackage fake("env");
  ScopedEnv a("TREWARD_PACKAGE_DIR", fake.pkg.string());
  setPackageDirResolver([] { return std::string(TREWARD_TEST_DIR) + "/.."; });
  const auto dirs = packageDirs();
  ASSERT_FALSE(dirs.empty());
  EXPECT_EQ(dirs.front(), fake.pkg.string());
  EXPECT_EQ(findPackageFile("config/tasks/fake_task.yaml"), (fake.pkg / "config/tasks/fake_task.yaml").string());
  // a file the override lacks falls through to the next directories
  EXPECT_FALSE(findPackageFile("config/tasks/hopper.yaml").empty());
  setPackageDirResolver({});
}

TEST(PackagePaths, ResolverIsAskedOnceAndComesBeforeRosPackagePath) {
  FakePackage resolved("resolver"), listed("rpp");
  ScopedEnv a("TREWARD_PACKAGE_DIR", std::nullopt), b("ROS_PACKAGE_PATH", listed.root.string());
  int calls = 0;
  const std::string dir = resolved.pkg.string();
  setPackageDirResolver([&calls, dir] {
    ++calls;
    return dir;
  });
  auto dirs = packageDirs();
  dirs = packageDirs();
  EXPECT_EQ(calls, 1);
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_EQ(dirs[0], resolved.pkg.string());
  EXPECT_EQ(dirs[1], listed.pkg.string());
  setPackageDirResolver({});
}

TEST(PackagePaths, RosPackagePathTakesOnlyTheTrewardPackage) {
  FakePackage other("other", "not_treward"), mine("mine");
  // an entry may be the package itself or hold it; empty entries and other packages are ignored
  ScopedEnv a("TREWARD_PACKAGE_DIR", std::nullopt),
      b("ROS_PACKAGE_PATH", "::" + other.root.string() + ":" + other.pkg.string() + ":" + mine.pkg.string());
  setPackageDirResolver({});
  const auto dirs = packageDirs();
  ASSERT_FALSE(dirs.empty());
  EXPECT_EQ(dirs.front(), mine.pkg.string());
  for (const auto& d : dirs) EXPECT_NE(d, other.pkg.string());
}

TEST(PackagePaths, NoDuplicatesAndNoMissingDirectories) {
  ScopedEnv a("TREWARD_PACKAGE_DIR", "/nonexistent/treward_package_dir"),
      b("ROS_PACKAGE_PATH", std::string(TREWARD_TEST_DIR) + "/..");
  setPackageDirResolver([] { return std::string(TREWARD_TEST_DIR) + "/../"; });
  const auto dirs = packageDirs();
  for (size_t i = 0; i < dirs.size(); ++i) {
    EXPECT_NE(dirs[i], "/nonexistent/treward_package_dir");
    for (size_t j = i + 1; j < dirs.size(); ++j) EXPECT_NE(dirs[i], dirs[j]);
  }
  const std::string desc = treward::io::packageSearchDescription();
  EXPECT_NE(desc.find("TREWARD_PACKAGE_DIR"), std::string::npos) << desc;
  setPackageDirResolver({});
}

// The one name-or-path rule, and profiles found by it: a name in the given folder first, then
// config/profiles/; a path relative to the folder; a missing file or an unknown name is refused
// with its name.
TEST(PackagePaths, ProfilesByTheOneNameOrPathRule) {
  using treward::io::findProfile;
  using treward::io::isFileSpec;
  EXPECT_FALSE(isFileSpec("hopper"));
  EXPECT_FALSE(isFileSpec("standard"));
  EXPECT_TRUE(isFileSpec("my.yaml"));
  EXPECT_TRUE(isFileSpec("my.yml"));
  EXPECT_TRUE(isFileSpec("dir/my"));
  EXPECT_TRUE(isFileSpec("/abs/robot.yaml"));

  const std::string shipped = findProfile("standard");
  EXPECT_NE(shipped.find("config/profiles/standard.yaml"), std::string::npos) << shipped;
  const fs::path folder = fs::temp_directory_path() / ("treward_profiles_" + std::to_string(::getpid()));
  fs::create_directories(folder / "sub");
  { std::ofstream(folder / "standard.yaml") << "irl: {iterations: 2}\n"; }
  { std::ofstream(folder / "sub" / "mine.yaml") << "irl: {iterations: 3}\n"; }
  EXPECT_EQ(findProfile("standard", folder.string()), (folder / "standard.yaml").string());  // the folder's first
  EXPECT_EQ(findProfile("quick", folder.string()), findProfile("quick"));                     // then the shipped
  EXPECT_EQ(findProfile("sub/mine.yaml", folder.string()), (folder / "sub/mine.yaml").string());
  EXPECT_EQ(findProfile((folder / "sub/mine.yaml").string(), "/elsewhere"), (folder / "sub/mine.yaml").string());
  try {
    findProfile("sub/none.yaml", folder.string());
    ADD_FAILURE() << "a missing profile file was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find((folder / "sub/none.yaml").string() + "' does not exist"), std::string::npos)
        << e.what();
  }
  try {
    findProfile("no_such_profile");
    ADD_FAILURE() << "an unknown profile name was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown profile 'no_such_profile'"), std::string::npos) << e.what();
  }
  fs::remove_all(folder);
}
