// The committed test/data/s2_map_sequence.bin is what record_s2_map_sequence
// writes today from the simulator's lidar and go2_mapping's mapper (not data
// edited by hand, not stale): regenerate it and compare byte for byte.
#include <go2_params/package_path.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {
std::vector<char> bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
}  // namespace

TEST(S2Recording, TheCommittedSequenceIsTheRecordersOutput) {
  for (const char* p : {GO2_RECORDER, GO2_SEQUENCE}) {
    if (!std::filesystem::exists(p)) {
      GTEST_SKIP() << p << " not found";
    }
  }
  // S2 and the URDF through the package path: throws naming the package and the file
  // when either is missing (go2_rescue is not a dependency of go2_frontier).
  std::string s2, urdf;
  try {
    s2 = go2_params::findPackageFile("go2_rescue", "scenarios/s2.yaml");
  } catch (const std::exception& e) {
    FAIL() << "cannot find go2_rescue's scenarios/s2.yaml: " << e.what();
  }
  try {
    urdf = go2_params::findPackageFile("go2_sim_bullet", "urdf/go2.urdf");
  } catch (const std::exception& e) {
    FAIL() << "cannot find go2_sim_bullet's urdf/go2.urdf: " << e.what();
  }
  const std::string out =
      (std::filesystem::temp_directory_path() / "go2_frontier_s2_map_sequence_fresh.bin").string();
  const std::string cmd =
      std::string(GO2_RECORDER) + " " + s2 + " " + urdf + " " + out + " 5 > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::vector<char> fresh = bytes(out);
  const std::vector<char> committed = bytes(GO2_SEQUENCE);
  std::filesystem::remove(out);
  ASSERT_GT(committed.size(), 100000u);
  EXPECT_EQ(fresh.size(), committed.size());
  EXPECT_TRUE(fresh == committed) << "regenerate test/data/s2_map_sequence.bin (README, Tests)";
}
