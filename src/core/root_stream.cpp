#include "hooke/core/root_stream.hpp"

#include <numeric>

namespace hooke {

RootStream::RootStream(Teuchos::RCP<const Teuchos::Comm<int>> comm,
                       const std::vector<std::int64_t>& ids, std::int64_t count, std::int64_t chunk)
    : comm_(std::move(comm)), count_(count), chunk_(std::max<std::int64_t>(1, chunk)) {
  order_.resize(ids.size());
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::sort(order_.begin(), order_.end(), [&](auto a, auto b) { return ids[a] < ids[b]; });
  sorted_.resize(ids.size());
  for (std::size_t e = 0; e < ids.size(); ++e) sorted_[e] = ids[order_[e]];
  everyRankOrThrow(*comm_, [&] {
    const bool repeats = std::adjacent_find(sorted_.begin(), sorted_.end()) != sorted_.end();
    if (!sorted_.empty() && (repeats || sorted_.front() < 0 || sorted_.back() >= count_))
      throw std::invalid_argument("RootStream: a rank's ids repeat or lie outside [0, " +
                                  std::to_string(count_) + ")");
  });
  start_.resize(numChunks() + 1);
  for (std::int64_t c = 0; c <= numChunks(); ++c)
    start_[c] = std::lower_bound(sorted_.begin(), sorted_.end(), c * chunk_) - sorted_.begin();
}

std::vector<std::int64_t> RootStream::runs(std::int64_t c) const {
  std::vector<std::int64_t> result;
  for (std::size_t e = start_[c]; e < start_[c + 1]; ++e) {
    if (!result.empty() && result[result.size() - 2] + result.back() == sorted_[e])
      ++result.back();
    else
      result.insert(result.end(), {sorted_[e], 1});
  }
  return result;
}

}  // namespace hooke
