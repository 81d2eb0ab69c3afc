// GoogleTest main for tests that run on one or more MPI ranks: Tpetra starts MPI and Kokkos,
// only rank 0 prints, and the test fails if it failed on any rank.

#include <gtest/gtest.h>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Tpetra_Core.hpp>

#include <iostream>

namespace {

/// On ranks other than 0, print failures only, tagged with the rank.
class RankFailurePrinter : public ::testing::EmptyTestEventListener {
 public:
  explicit RankFailurePrinter(int rank) : rank_(rank) {}
  void OnTestPartResult(const ::testing::TestPartResult& result) override {
    if (result.failed())
      std::cerr << "[rank " << rank_ << "] " << (result.file_name() ? result.file_name() : "")
                << ":" << result.line_number() << ": " << result.summary() << std::endl;
  }

 private:
  int rank_;
};

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard tpetra(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  if (comm->getRank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new RankFailurePrinter(comm->getRank()));
  }
  const int local = RUN_ALL_TESTS();
  int global = 0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, local, Teuchos::outArg(global));
  return global;
}
