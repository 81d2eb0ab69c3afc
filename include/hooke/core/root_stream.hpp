#pragma once
// A distributed array written or read by rank 0 in global order, a chunk of global indices at a
// time, so that no rank ever holds it whole: to write, each rank sends rank 0 the entries it
// holds in the chunk and rank 0 hands the chunk on (to a file) before the next one comes; to
// read, rank 0 reads a chunk and sends each rank the entries it holds. Output files keep the
// user's node order, whatever the partition; a file of per-link values reaches the ranks
// without any of them but rank 0 holding it whole.

#include "hooke/core/collective.hpp"

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace hooke {

class RootStream {
 public:
  /// Entries a message at most: 24 bytes a node make 1.5 MB, large enough that a message's
  /// latency is lost in its transfer.
  static constexpr std::int64_t kChunk = std::int64_t{1} << 16;

  /// `ids`: the global index, in 0, ..., count - 1, of each of this rank's entries (its owned
  /// nodes, the links it writes, the local links it is to be given values of). A gather needs
  /// each index held by one rank alone (it checks); a scatter gives an index to every rank
  /// that holds it. Collective; throws std::invalid_argument on every rank if a rank's ids
  /// repeat or lie outside [0, count).
  RootStream(Teuchos::RCP<const Teuchos::Comm<int>> comm, const std::vector<std::int64_t>& ids,
             std::int64_t count, std::int64_t chunk = kChunk);

  /// The number of global indices.
  std::int64_t size() const { return count_; }
  const Teuchos::Comm<int>& comm() const { return *comm_; }

  /// Collective. Each rank's `local(i, out)` writes the `width` values of its entry i to out[0],
  /// ..., out[width - 1]; rank 0's `consume(first, values)` is given entries first, first + 1,
  /// ... (values.size() / width of them), chunk after chunk in increasing order (one empty
  /// chunk when there are no entries). An exception
  /// from consume ends its calls, not the others' sending: it is raised on every rank once the
  /// last chunk has gone, as is a chunk with entries no rank holds (a defect).
  template <class T, class Local, class Consume>
  void gather(int width, const Local& local, const Consume& consume) const;

  /// Collective, the other way: rank 0's `produce(first, values)` fills `values` (width values
  /// an entry) with entries first, first + 1, ..., chunk after chunk; each rank's
  /// `store(i, in)` is given its entry i's. An exception from produce is raised on every rank
  /// at the end; the entries stored after it are zeros.
  template <class T, class Produce, class Store>
  void scatter(int width, const Produce& produce, const Store& store) const;

 private:
  /// One empty chunk when there are no entries, so that a writer still opens and closes its
  /// array.
  std::int64_t numChunks() const {
    return std::max<std::int64_t>(1, (count_ + chunk_ - 1) / chunk_);
  }
  /// This rank's entries in chunk c as runs of consecutive ids: first, length, first, length...
  std::vector<std::int64_t> runs(std::int64_t c) const;
  /// Rank 0: `each(first, length, at)` for each run of chunk c, its first entry's place in the
  /// chunk and its first value's in the run's values.
  template <class Each>
  void place(std::int64_t c, const std::vector<std::int64_t>& runs, Each&& each) const;

  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  std::int64_t count_ = 0, chunk_ = kChunk;
  std::vector<std::int64_t> sorted_;  ///< this rank's ids, increasing
  std::vector<std::size_t> order_;    ///< the local entry of each of sorted_
  std::vector<std::size_t> start_;    ///< chunk c's entries: sorted_[start_[c]] ...
};

// ---------------------------------------------------------------------------------------------

template <class Each>
void RootStream::place(std::int64_t c, const std::vector<std::int64_t>& runs, Each&& each) const {
  std::size_t at = 0;
  for (std::size_t r = 0; r + 1 < runs.size(); r += 2) {
    each(runs[r] - c * chunk_, runs[r + 1], at);
    at += static_cast<std::size_t>(runs[r + 1]);
  }
}

template <class T, class Local, class Consume>
void RootStream::gather(int width, const Local& local, const Consume& consume) const {
  const auto w = static_cast<std::size_t>(width);
  std::exception_ptr failure;
  std::vector<T> mine, chunk;
  std::vector<std::int64_t> theirRuns;
  std::vector<T> theirs;
  std::vector<char> filled;
  for (std::int64_t c = 0; c < numChunks(); ++c) {
    const auto myRuns = runs(c);
    mine.resize(w * (start_[c + 1] - start_[c]));
    for (std::size_t e = start_[c]; e < start_[c + 1]; ++e)
      local(order_[e], mine.data() + w * (e - start_[c]));
    if (comm_->getRank() != 0) {
      sendVector(*comm_, myRuns, 0);
      sendVector(*comm_, mine, 0);
      continue;
    }
    const std::int64_t entries = std::min(count_ - c * chunk_, chunk_);
    chunk.assign(w * static_cast<std::size_t>(entries), T{});
    filled.assign(static_cast<std::size_t>(entries), 0);
    const auto take = [&](const std::vector<std::int64_t>& runs, const std::vector<T>& values) {
      place(c, runs, [&](std::int64_t first, std::int64_t length, std::size_t at) {
        for (std::int64_t k = first; k < first + length; ++k) {
          if (filled[k]) throw std::logic_error("RootStream: entry held twice");
          filled[k] = 1;
        }
        std::memcpy(chunk.data() + w * first, values.data() + w * at, sizeof(T) * w * length);
      });
    };
    try {
      take(myRuns, mine);
    } catch (...) {
      if (!failure) failure = std::current_exception();
    }
    for (int rank = 1; rank < comm_->getSize(); ++rank) {
      receiveVector(*comm_, rank, theirRuns);
      receiveVector(*comm_, rank, theirs);
      try {
        take(theirRuns, theirs);
      } catch (...) {
        if (!failure) failure = std::current_exception();
      }
    }
    if (failure) continue;
    try {
      if (std::find(filled.begin(), filled.end(), 0) != filled.end())
        throw std::logic_error("RootStream: an entry of chunk " + std::to_string(c) +
                               " is held by no rank");
      consume(c * chunk_, chunk);
    } catch (...) {
      failure = std::current_exception();
    }
  }
  raiseFirstFailure(*comm_, failure);
}

template <class T, class Produce, class Store>
void RootStream::scatter(int width, const Produce& produce, const Store& store) const {
  const auto w = static_cast<std::size_t>(width);
  std::exception_ptr failure;
  std::vector<T> mine, chunk, theirs;
  std::vector<std::int64_t> theirRuns;
  for (std::int64_t c = 0; c < numChunks(); ++c) {
    const auto myRuns = runs(c);
    if (comm_->getRank() != 0) {
      sendVector(*comm_, myRuns, 0);
      receiveVector(*comm_, 0, mine);
    } else {
      const std::int64_t entries = std::min(count_ - c * chunk_, chunk_);
      chunk.assign(w * static_cast<std::size_t>(entries), T{});
      if (!failure) {
        try {
          produce(c * chunk_, chunk);
        } catch (...) {
          failure = std::current_exception();
          chunk.assign(chunk.size(), T{});
        }
      }
      const auto pick = [&](const std::vector<std::int64_t>& runs, std::vector<T>& values) {
        values.clear();
        place(c, runs, [&](std::int64_t first, std::int64_t length, std::size_t) {
          values.insert(values.end(), chunk.begin() + w * first,
                        chunk.begin() + w * (first + length));
        });
      };
      for (int rank = 1; rank < comm_->getSize(); ++rank) {
        receiveVector(*comm_, rank, theirRuns);
        pick(theirRuns, theirs);
        sendVector(*comm_, theirs, rank);
      }
      pick(myRuns, mine);
    }
    for (std::size_t e = start_[c]; e < start_[c + 1]; ++e)
      store(order_[e], mine.data() + w * (e - start_[c]));
  }
  raiseFirstFailure(*comm_, failure);
}

}  // namespace hooke
