// Where tests write their files: under this build tree, so that the tests of two build trees
// running at once (two worktrees, CI beside a developer) never share a directory.
#pragma once

#include <filesystem>

namespace millsim::test {

inline std::filesystem::path test_scratch_root() {
  const std::filesystem::path root = MILLSIM_TEST_SCRATCH_DIR;
  std::filesystem::create_directories(root);
  return root;
}

} // namespace millsim::test
