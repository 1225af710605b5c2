#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "lost/common/files.hpp"
#include "../temp_dir.hpp"

using lost::common::FolderBusy;
using lost::common::FolderLock;

TEST(FolderLock, OneHolderAtATimeAndTheSecondIsToldWho) {
  lost::test::TempDir tmp;
  const auto dir = tmp.path / "logs";
  {
    FolderLock first(dir, "monitor.lock");
    EXPECT_TRUE(std::filesystem::is_directory(dir));
    // flock excludes other open file descriptions: another process, as a second monitor would be.
    const pid_t child = fork();
    if (child == 0) {
      try {
        FolderLock second(dir, "monitor.lock");
        _exit(0);
      } catch (const FolderBusy& e) {
        _exit(std::string(e.what()).find("pid " + std::to_string(getppid())) != std::string::npos ? 3 : 4);
      }
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3) << "the second holder must fail, naming the first's pid";
  }
  FolderLock again(dir, "monitor.lock");   // released with its holder
  SUCCEED();
}
