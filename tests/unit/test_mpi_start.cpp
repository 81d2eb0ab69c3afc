// Open MPI's transport is chosen for one machine only when the launcher says every rank is on
// it; what the environment already chooses, or another launcher's placement, stands.

#include "hooke/core/mpi_start.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <optional>
#include <string>

namespace {

const char* const kNames[] = {"OMPI_COMM_WORLD_SIZE",
                              "OMPI_COMM_WORLD_LOCAL_SIZE",
                              "PMIX_RANK",
                              "PMI_RANK",
                              "SLURM_PROCID",
                              "OMPI_MCA_pml",
                              "OMPI_MCA_ess_singleton_isolated"};

/// The variables above, each unset for the test and put back after it.
class MpiStart : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : kNames) {
      if (const char* value = std::getenv(name)) saved_[name] = value;
      unsetenv(name);
    }
  }
  void TearDown() override {
    for (const char* name : kNames) unsetenv(name);
    for (const auto& [name, value] : saved_) setenv(name.c_str(), value.c_str(), 1);
  }
  static std::optional<std::string> get(const char* name) {
    const char* value = std::getenv(name);
    return value ? std::optional<std::string>(value) : std::nullopt;
  }

 private:
  std::map<std::string, std::string> saved_;
};

TEST_F(MpiStart, AProcessAloneTakesSharedMemoryAndNoDaemon) {
  hooke::chooseLocalMpiTransport();
  EXPECT_EQ(get("OMPI_MCA_pml"), "ob1");
  EXPECT_EQ(get("OMPI_MCA_ess_singleton_isolated"), "1");
}

TEST_F(MpiStart, MpirunsRanksOnOneMachineTakeSharedMemory) {
  setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  setenv("OMPI_COMM_WORLD_LOCAL_SIZE", "2", 1);
  hooke::chooseLocalMpiTransport();
  EXPECT_EQ(get("OMPI_MCA_pml"), "ob1");
  EXPECT_EQ(get("OMPI_MCA_ess_singleton_isolated"), std::nullopt);
}

TEST_F(MpiStart, RanksOnSeveralMachinesKeepOpenMpisChoice) {
  setenv("OMPI_COMM_WORLD_SIZE", "64", 1);
  setenv("OMPI_COMM_WORLD_LOCAL_SIZE", "32", 1);
  hooke::chooseLocalMpiTransport();
  EXPECT_EQ(get("OMPI_MCA_pml"), std::nullopt);
}

TEST_F(MpiStart, AnotherLaunchersPlacementIsNotGuessed) {
  for (const char* launcher : {"PMIX_RANK", "PMI_RANK", "SLURM_PROCID"}) {
    setenv(launcher, "0", 1);
    hooke::chooseLocalMpiTransport();
    EXPECT_EQ(get("OMPI_MCA_pml"), std::nullopt) << launcher;
    EXPECT_EQ(get("OMPI_MCA_ess_singleton_isolated"), std::nullopt) << launcher;
    unsetenv(launcher);
  }
}

TEST_F(MpiStart, TheUsersChoiceIsKept) {
  setenv("OMPI_MCA_pml", "ucx", 1);
  setenv("OMPI_MCA_ess_singleton_isolated", "0", 1);
  hooke::chooseLocalMpiTransport();
  EXPECT_EQ(get("OMPI_MCA_pml"), "ucx");
  EXPECT_EQ(get("OMPI_MCA_ess_singleton_isolated"), "0");
}

}  // namespace
