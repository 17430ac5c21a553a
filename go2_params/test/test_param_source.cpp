#include <go2_params/package_path.h>
#include <go2_params/yaml_param_source.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using go2_params::YamlParamSource;

namespace {

YamlParamSource doc(const char* text) {
  return YamlParamSource(YAML::Load(text), "test.yaml");
}

}  // namespace

TEST(YamlParamSource, NestedLookupAndDefaults) {
  const auto s = doc("a: {b: {c: 2.5, n: 3}}\nflag: true\nname: x\nlist: [1, 2.5]\n");
  double c = 0;
  EXPECT_TRUE(s.getDouble("a/b/c", c));
  EXPECT_DOUBLE_EQ(c, 2.5);
  int n = 0;
  EXPECT_TRUE(s.getInt("a/b/n", n));
  EXPECT_EQ(n, 3);
  double keep = 7;
  EXPECT_FALSE(s.getDouble("a/b/missing", keep));
  EXPECT_DOUBLE_EQ(keep, 7);
  bool f = false;
  EXPECT_TRUE(s.getBool("flag", f));
  EXPECT_TRUE(f);
  std::vector<double> l;
  EXPECT_TRUE(s.getDoubleList("list", l));
  ASSERT_EQ(l.size(), 2u);
  EXPECT_DOUBLE_EQ(l[1], 2.5);
  EXPECT_EQ(s.keys("a/b").size(), 2u);
}

TEST(YamlParamSource, WrongTypeNamesFileAndKey) {
  const auto s = doc("a: {b: hello}\n");
  double v = 0;
  try {
    s.getDouble("a/b", v);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml: a/b"), std::string::npos) << e.what();
  }
}

TEST(YamlParamSource, PrefixAndRangeChecks) {
  const auto s = doc("ctl: {speed: -1, ok: 0.5}\n");
  const auto sub = s.sub("ctl");
  double ok = 0;
  go2_params::readInRange(*sub, "ok", ok, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(ok, 0.5);
  double speed = 0.5;
  try {
    go2_params::readPositive(*sub, "speed", speed);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ctl/speed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos) << e.what();
  }
}

TEST(YamlParamSource, MergeOverrides) {
  auto s = doc("a: {x: 1, y: 2}\n");
  s.merge(YAML::Load("a: {y: 5}\n"));
  double x = 0, y = 0;
  s.getDouble("a/x", x);
  s.getDouble("a/y", y);
  EXPECT_DOUBLE_EQ(x, 1);
  EXPECT_DOUBLE_EQ(y, 5);
}

TEST(YamlParamSource, MissingFileNamesIt) {
  EXPECT_THROW(YamlParamSource::fromFile("/nonexistent/x.yaml"), std::invalid_argument);
}

TEST(YamlParamSource, ListElementsByIndex) {
  const auto s = doc("c: [{name: controller, period_s: 0.02}, {name: mapper, trigger: points}]\n");
  const std::vector<std::string> k = s.keys("c");
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k[1], "1");
  std::string name;
  EXPECT_TRUE(s.getString("c/1/name", name));
  EXPECT_EQ(name, "mapper");
  double p = 0;
  EXPECT_TRUE(s.getDouble("c/0/period_s", p));
  EXPECT_DOUBLE_EQ(p, 0.02);
  EXPECT_TRUE(s.has("c/1/trigger"));
  EXPECT_FALSE(s.has("c/0/trigger"));
  EXPECT_FALSE(s.has("c/2/name"));
  EXPECT_EQ(s.keys("c/0").size(), 2u);
}

TEST(PackagePath, FindsPackagesThroughTheEnvironment) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("go2_params_pkg_" + std::to_string(getpid()));
  fs::create_directories(root / "src" / "pkg_a" / "scenarios");
  fs::create_directories(root / "install" / "share" / "pkg_b");
  std::ofstream(root / "src" / "pkg_a" / "package.xml") << "<package><name>pkg_a</name></package>";
  std::ofstream(root / "src" / "pkg_a" / "scenarios" / "s.yaml") << "x: 1\n";
  std::ofstream(root / "install" / "share" / "pkg_b" / "package.xml")
      << "<package><name>pkg_b</name></package>";
  setenv("ROS_PACKAGE_PATH", (root / "src").c_str(), 1);
  setenv("CMAKE_PREFIX_PATH", (root / "install").c_str(), 1);
  EXPECT_EQ(go2_params::findPackageDir("pkg_a"), (root / "src" / "pkg_a").string());
  EXPECT_EQ(go2_params::findPackageDir("pkg_b"), (root / "install" / "share" / "pkg_b").string());
  EXPECT_EQ(go2_params::findPackageFile("pkg_a", "scenarios/s.yaml"),
            (root / "src" / "pkg_a" / "scenarios" / "s.yaml").string());
  EXPECT_THROW(go2_params::findPackageFile("pkg_a", "scenarios/none.yaml"), std::runtime_error);
  try {
    go2_params::findPackageDir("pkg_c");
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("pkg_c"), std::string::npos) << e.what();
  }
  fs::remove_all(root);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
