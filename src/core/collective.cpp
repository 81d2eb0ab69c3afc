#include "hooke/core/collective.hpp"

#include "hooke/core/error.hpp"

#include <mpi.h>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <iostream>
#include <limits>
#include <new>
#include <thread>
#include <tuple>

namespace hooke {

namespace {

// The kinds an error keeps when it is raised on another rank.
enum Kind : int { kInput = 1, kSolver, kOutput, kOther };

std::pair<int, std::string> describe(const std::exception_ptr& failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const InputError& e) {
    return {kInput, e.what()};
  } catch (const SolverError& e) {
    return {kSolver, e.what()};
  } catch (const OutputError& e) {
    return {kOutput, e.what()};
  } catch (const std::bad_alloc&) {
    return {kOther, "out of memory"};
  } catch (const std::exception& e) {
    return {kOther, e.what()};
  } catch (const char* e) {
    // NOX throws string literals.
    return {kOther, e};
  } catch (...) {
    return {kOther, "unknown exception"};
  }
}

}  // namespace

void raiseFirstFailure(const Teuchos::Comm<int>& comm, const std::exception_ptr& failure) {
  const int size = comm.getSize();
  if (size == 1) {
    if (failure) std::rethrow_exception(failure);
    return;
  }
  const int mine = failure ? comm.getRank() : size;
  int first = size;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, mine, Teuchos::outArg(first));
  if (first == size) return;
  auto [kind, message] =
      failure && first == comm.getRank() ? describe(failure) : std::pair<int, std::string>();
  Teuchos::broadcast(comm, first, &kind);
  int length = static_cast<int>(message.size());
  Teuchos::broadcast(comm, first, &length);
  message.resize(length);
  if (length > 0) Teuchos::broadcast(comm, first, length, &message[0]);
  switch (kind) {
    case kInput:
      throw InputError(message);
    case kSolver:
      throw SolverError(message);
    case kOutput:
      throw OutputError(message);
    default:
      throw RankError(first, message);
  }
}

// Pieces of at most this many values a message: MPI counts are ints.
constexpr long long kChunk = 1 << 26;

template <class T>
void broadcastVector(const Teuchos::Comm<int>& comm, std::vector<T>& values) {
  long long size = static_cast<long long>(values.size());
  Teuchos::broadcast(comm, 0, &size);
  values.resize(size);
  for (long long at = 0; at < size; at += kChunk) {
    const int count = static_cast<int>(std::min(kChunk, size - at));
    Teuchos::broadcast(comm, 0, count, values.data() + at);
  }
}

template <class T>
void sendVector(const Teuchos::Comm<int>& comm, const T* values, long long size, int to) {
  Teuchos::send(comm, 1, &size, to);
  for (long long at = 0; at < size; at += kChunk)
    Teuchos::send(comm, static_cast<int>(std::min(kChunk, size - at)), values + at, to);
}

template <class T>
void receiveVector(const Teuchos::Comm<int>& comm, int from, std::vector<T>& values) {
  long long size = 0;
  Teuchos::receive(comm, from, 1, &size);
  values.resize(size);
  for (long long at = 0; at < size; at += kChunk)
    Teuchos::receive(comm, from, static_cast<int>(std::min(kChunk, size - at)), values.data() + at);
}

template <class T>
MPI_Datatype mpiType();
template <>
MPI_Datatype mpiType<int>() {
  return MPI_INT;
}
template <>
MPI_Datatype mpiType<long>() {
  return MPI_LONG;
}
template <>
MPI_Datatype mpiType<long long>() {
  return MPI_LONG_LONG;
}
template <>
MPI_Datatype mpiType<double>() {
  return MPI_DOUBLE;
}
template <>
MPI_Datatype mpiType<std::array<double, 3>>() {
  // Committed once, on the first exchange of triples; MPI_Finalize frees it.
  static const MPI_Datatype triple = [] {
    MPI_Datatype type;
    MPI_Type_contiguous(3, MPI_DOUBLE, &type);
    MPI_Type_commit(&type);
    return type;
  }();
  return triple;
}

template <class T>
std::vector<T> allToAll(const Teuchos::Comm<int>& comm, std::vector<T> values,
                        const std::vector<long long>& counts, std::vector<long long>* received) {
  const int ranks = comm.getSize();
  const auto* mpi = dynamic_cast<const Teuchos::MpiComm<int>*>(&comm);
  if (ranks == 1 || !mpi) {
    if (received) *received = counts;
    return values;
  }
  std::vector<long long> from(ranks);
  const MPI_Comm raw = (*mpi->getRawMpiComm())();
  MPI_Alltoall(counts.data(), 1, MPI_LONG_LONG, from.data(), 1, MPI_LONG_LONG, raw);
  // MPI's counts and displacements are ints; the ranks agree before any of them throws.
  int tooMany = 0;
  const auto offsets = [&](const std::vector<long long>& sizes) {
    std::vector<int> counted(sizes.size()), at(sizes.size());
    long long sum = 0;
    for (size_t p = 0; p < sizes.size(); ++p) {
      tooMany |= sum + sizes[p] > std::numeric_limits<int>::max();
      counted[p] = static_cast<int>(sizes[p]);
      at[p] = static_cast<int>(sum);
      sum += sizes[p];
    }
    return std::make_tuple(counted, at, sum);
  };
  const auto [sendCounts, sendAt, sent] = offsets(counts);
  const auto [receiveCounts, receiveAt, total] = offsets(from);
  MPI_Allreduce(MPI_IN_PLACE, &tooMany, 1, MPI_INT, MPI_MAX, raw);
  if (tooMany)
    throw std::length_error("an exchange between the ranks of over 2^31 values on one rank");
  if (sent != static_cast<long long>(values.size()))
    throw std::logic_error("allToAll: the counts do not add up to the values");
  std::vector<T> result(total);
  MPI_Alltoallv(values.data(), sendCounts.data(), sendAt.data(), mpiType<T>(), result.data(),
                receiveCounts.data(), receiveAt.data(), mpiType<T>(), raw);
  if (received) *received = std::move(from);
  return result;
}

template std::vector<int> allToAll(const Teuchos::Comm<int>&, std::vector<int>,
                                   const std::vector<long long>&, std::vector<long long>*);
template std::vector<long> allToAll(const Teuchos::Comm<int>&, std::vector<long>,
                                    const std::vector<long long>&, std::vector<long long>*);
template std::vector<long long> allToAll(const Teuchos::Comm<int>&, std::vector<long long>,
                                         const std::vector<long long>&, std::vector<long long>*);
template std::vector<double> allToAll(const Teuchos::Comm<int>&, std::vector<double>,
                                      const std::vector<long long>&, std::vector<long long>*);
template std::vector<std::array<double, 3>> allToAll(const Teuchos::Comm<int>&,
                                                     std::vector<std::array<double, 3>>,
                                                     const std::vector<long long>&,
                                                     std::vector<long long>*);

int ranksOnThisMachine(const Teuchos::Comm<int>& comm) {
  const auto* mpi = dynamic_cast<const Teuchos::MpiComm<int>*>(&comm);
  if (comm.getSize() == 1 || !mpi) return 1;
  MPI_Comm machine = MPI_COMM_NULL;
  MPI_Comm_split_type((*mpi->getRawMpiComm())(), MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &machine);
  int size = 1;
  MPI_Comm_size(machine, &size);
  MPI_Comm_free(&machine);
  return size;
}

template void sendVector(const Teuchos::Comm<int>&, const int*, long long, int);
template void sendVector(const Teuchos::Comm<int>&, const long*, long long, int);
template void sendVector(const Teuchos::Comm<int>&, const long long*, long long, int);
template void sendVector(const Teuchos::Comm<int>&, const double*, long long, int);
template void receiveVector(const Teuchos::Comm<int>&, int, std::vector<int>&);
template void receiveVector(const Teuchos::Comm<int>&, int, std::vector<long>&);
template void receiveVector(const Teuchos::Comm<int>&, int, std::vector<long long>&);
template void receiveVector(const Teuchos::Comm<int>&, int, std::vector<double>&);

template void broadcastVector(const Teuchos::Comm<int>&, std::vector<char>&);
template void broadcastVector(const Teuchos::Comm<int>&, std::vector<int>&);
template void broadcastVector(const Teuchos::Comm<int>&, std::vector<long long>&);
template void broadcastVector(const Teuchos::Comm<int>&, std::vector<long>&);
template void broadcastVector(const Teuchos::Comm<int>&, std::vector<double>&);

namespace {

// Long enough for every rank of a failure all agree on to reach the end of main (they come
// straight from the same collective); short enough that a job stuck waiting for a failed rank
// ends well inside any batch system's patience.
constexpr auto kPatience = std::chrono::seconds(10);

}  // namespace

struct ExitAgreement::Impl {
  MPI_Comm comm = MPI_COMM_NULL;
};

ExitAgreement::ExitAgreement() : impl_(new Impl) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) MPI_Comm_dup(MPI_COMM_WORLD, &impl_->comm);
}

ExitAgreement::~ExitAgreement() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (impl_->comm != MPI_COMM_NULL && !finalized) MPI_Comm_free(&impl_->comm);
  delete impl_;
}

int ExitAgreement::finish(int code, const std::string& message) {
  int size = 1, rank = 0;
  if (impl_->comm != MPI_COMM_NULL) {
    MPI_Comm_size(impl_->comm, &size);
    MPI_Comm_rank(impl_->comm, &rank);
  }
  if (size == 1) {
    if (code != 0) std::cerr << message;
    return code;
  }
  // The worst code, and (negated, so that MAX finds it) the lowest rank that failed.
  int mine[2] = {code, code != 0 ? -rank : -size}, all[2] = {0, 0};
  MPI_Request request;
  MPI_Iallreduce(mine, all, 2, MPI_INT, MPI_MAX, impl_->comm, &request);
  if (code == 0) {
    MPI_Wait(&request, MPI_STATUS_IGNORE);
  } else {
    const auto deadline = std::chrono::steady_clock::now() + kPatience;
    for (int done = 0;;) {
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
      if (done) break;
      if (std::chrono::steady_clock::now() > deadline) {
        std::cerr << message << "hooke: rank " << rank
                  << " failed while other ranks wait in a collective for it; ending the job\n";
        MPI_Abort(MPI_COMM_WORLD, code);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  if (all[0] != 0 && -all[1] == rank) std::cerr << message;
  return all[0];
}

void printWarnings(const Teuchos::Comm<int>& comm, const std::vector<std::string>& warnings,
                   std::size_t from) {
  if (comm.getRank() != 0) return;
  for (std::size_t w = from; w < warnings.size(); ++w)
    std::cerr << "hooke: warning: " << warnings[w] << '\n';
}

}  // namespace hooke
