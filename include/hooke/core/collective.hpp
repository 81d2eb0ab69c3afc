#pragma once
// Failures every rank agrees on. A rank that throws while the others enter a collective leaves
// them waiting forever, so work that can fail on one rank alone (reading or writing a file,
// whatever only rank 0 does) runs through these helpers: each ends in a collective that tells
// every rank how the work went, and a failure anywhere is raised on every rank, as the same
// error, at the same point. What still escapes on one rank alone is caught by ExitAgreement.

#include <Teuchos_Comm.hpp>

#include <algorithm>
#include <exception>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hooke {

/// An error that is not one of Hooke's own (an allocation failure, a defect), raised on every
/// rank after it happened on `rank()`.
class RankError : public std::runtime_error {
 public:
  RankError(int rank, const std::string& message) : std::runtime_error(message), rank_(rank) {}
  int rank() const { return rank_; }

 private:
  int rank_;
};

/// Raises, on every rank, the error of the lowest rank whose `failure` is set (the kind of
/// error it was: InputError, SolverError, OutputError, or else a RankError naming that rank; on
/// one rank the error itself); returns if none is. Collective.
void raiseFirstFailure(const Teuchos::Comm<int>& comm, const std::exception_ptr& failure);

/// Runs `work` on rank `rank` only; its error, if any, is raised on every rank. Collective.
template <class Work>
void onRankOrThrow(const Teuchos::Comm<int>& comm, int rank, Work&& work) {
  std::exception_ptr failure;
  if (comm.getRank() == rank) {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
  }
  raiseFirstFailure(comm, failure);
}

/// Runs `work` on rank 0 only; its error, if any, is raised on every rank. Collective.
template <class Work>
void onRootOrThrow(const Teuchos::Comm<int>& comm, Work&& work) {
  onRankOrThrow(comm, 0, std::forward<Work>(work));
}

/// Runs `work` on every rank; if it failed on any, the lowest such rank's error is raised on
/// every rank. Collective.
template <class Work>
void everyRankOrThrow(const Teuchos::Comm<int>& comm, Work&& work) {
  std::exception_ptr failure;
  try {
    work();
  } catch (...) {
    failure = std::current_exception();
  }
  raiseFirstFailure(comm, failure);
}

/// Sends rank 0's `values` to every rank, in pieces small enough for MPI's int counts.
template <class T>
void broadcastVector(const Teuchos::Comm<int>& comm, std::vector<T>& values);

/// Sends `values` to rank `to`, which receives them with receiveVector(comm, from, ...): one
/// message of the size, then pieces small enough for MPI's int counts.
template <class T>
void sendVector(const Teuchos::Comm<int>& comm, const T* values, long long size, int to);
template <class T>
void sendVector(const Teuchos::Comm<int>& comm, const std::vector<T>& values, int to) {
  sendVector(comm, values.data(), static_cast<long long>(values.size()), to);
}
template <class T>
void receiveVector(const Teuchos::Comm<int>& comm, int from, std::vector<T>& values);

/// Collective (one MPI_Alltoallv): `values` holds what goes to each rank in turn, counts[p] of
/// them to rank p; returns what the ranks sent this one, in the order of their ranks (on one
/// rank, `values` itself), and sets `received` (if given) to how many came from each. Throws
/// std::length_error on every rank when more than MPI's int counts would go to or come from
/// one rank. T: int, long, long long, double, std::array<double, 3>.
template <class T>
std::vector<T> allToAll(const Teuchos::Comm<int>& comm, std::vector<T> values,
                        const std::vector<long long>& counts,
                        std::vector<long long>* received = nullptr);

/// `values`, `width` a record, regrouped by destination for allToAll: dest(r) of record r, one
/// rank after another, each rank's in their order; `counts` set to the values for each.
template <class T, class Dest>
std::vector<T> bucket(const std::vector<T>& values, int width, int ranks, Dest&& dest,
                      std::vector<long long>& counts) {
  const std::size_t records = values.size() / width;
  counts.assign(ranks, 0);
  std::vector<int> to(records);
  for (std::size_t r = 0; r < records; ++r) counts[to[r] = dest(r)] += width;
  std::vector<long long> at(ranks, 0);
  std::partial_sum(counts.begin(), counts.end() - 1, at.begin() + 1);
  std::vector<T> out(values.size());
  for (std::size_t r = 0; r < records; ++r) {
    std::copy_n(&values[r * width], width, &out[at[to[r]]]);
    at[to[r]] += width;
  }
  return out;
}

/// Collective: how many ranks of `comm` share this rank's machine (and its memory).
int ranksOnThisMachine(const Teuchos::Comm<int>& comm);

/// Ends a multi-rank job together. Every rank calls finish() once, on the way out of main: a
/// barrier on a communicator of its own, so that it can never be mistaken for a collective the
/// run was in. A rank that failed waits a bounded time there; if some rank does not come (it is
/// waiting in a collective for the failed one), the failed rank aborts the job with its exit
/// code, which mpirun returns. Otherwise every rank returns the worst exit code of the job, and
/// the lowest failing rank alone prints its message.
class ExitAgreement {
 public:
  ExitAgreement();
  ExitAgreement(const ExitAgreement&) = delete;
  ExitAgreement& operator=(const ExitAgreement&) = delete;
  ~ExitAgreement();

  /// `code` is this rank's exit code (0: success), `message` what it has to say of a failure.
  int finish(int code, const std::string& message);

 private:
  struct Impl;
  Impl* impl_;
};

/// Prints warnings[from], warnings[from + 1], ... as "hooke: warning: ..." on rank 0 only: rank 0
/// reads every input, so its list is the whole one, and each warning is printed once.
void printWarnings(const Teuchos::Comm<int>& comm, const std::vector<std::string>& warnings,
                   std::size_t from = 0);

}  // namespace hooke
