// Rank 0 writes and reads distributed arrays in global order a chunk at a time
// (core/root_stream.hpp). Run on 1, 2 and 3 ranks: the entries are dealt to the ranks out of
// order and in runs of mixed lengths, so that chunks cut runs and every rank holds part of most
// chunks.

#include "hooke/core/root_stream.hpp"

#include "hooke/core/error.hpp"
#include "hooke/output/root_file.hpp"

#include <gtest/gtest.h>
#include <Teuchos_DefaultComm.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace {

using namespace hooke;

Teuchos::RCP<const Teuchos::Comm<int>> world() { return Teuchos::DefaultComm<int>::getComm(); }

/// This rank's share of 0 ... count - 1: runs of 1 to 9 entries dealt round the ranks, in a
/// shuffled local order.
std::vector<std::int64_t> dealtIds(std::int64_t count, const Teuchos::Comm<int>& comm) {
  std::mt19937 draw(11);
  std::uniform_int_distribution<std::int64_t> length(1, 9);
  std::vector<std::int64_t> ids;
  int rank = 0;
  for (std::int64_t first = 0; first < count; rank = (rank + 1) % comm.getSize()) {
    const std::int64_t end = std::min(count, first + length(draw));
    for (; first < end; ++first)
      if (rank == comm.getRank()) ids.push_back(first);
  }
  std::shuffle(ids.begin(), ids.end(), std::mt19937(comm.getRank() + 3));
  return ids;
}

double valueOf(std::int64_t id, int c) { return 10.0 * id + c + 0.25; }

TEST(RootStream, GathersEveryEntryOnceInGlobalOrderChunkByChunk) {
  const auto comm = world();
  for (const std::int64_t count : {0, 1, 37, 500}) {
    const auto ids = dealtIds(count, *comm);
    const RootStream stream(comm, ids, count, 64);
    EXPECT_EQ(stream.size(), count);
    std::vector<std::int64_t> firsts;
    std::vector<double> all;
    stream.gather<double>(
        3,
        [&](std::size_t i, double* out) {
          for (int c = 0; c < 3; ++c) out[c] = valueOf(ids[i], c);
        },
        [&](std::int64_t first, const std::vector<double>& values) {
          firsts.push_back(first);
          all.insert(all.end(), values.begin(), values.end());
        });
    if (comm->getRank() != 0) {
      EXPECT_TRUE(firsts.empty());
      continue;
    }
    // One empty chunk when there is nothing: a writer still opens and closes its array.
    const std::int64_t chunks = std::max<std::int64_t>(1, (count + 63) / 64);
    // EXPECT, not ASSERT: rank 0 must go on to the next count's collectives with the others.
    EXPECT_EQ(static_cast<std::int64_t>(firsts.size()), chunks) << count;
    for (std::size_t c = 0; c < firsts.size(); ++c) EXPECT_EQ(firsts[c], 64 * c);
    EXPECT_EQ(static_cast<std::int64_t>(all.size()), 3 * count);
    std::int64_t wrong = 0;
    for (std::size_t v = 0; v < all.size(); ++v)
      wrong += all[v] != valueOf(static_cast<std::int64_t>(v / 3), static_cast<int>(v % 3));
    EXPECT_EQ(wrong, 0) << count;
  }
}

TEST(RootStream, ScattersEachRankItsEntries) {
  const auto comm = world();
  const std::int64_t count = 300;
  const auto ids = dealtIds(count, *comm);
  const RootStream stream(comm, ids, count, 32);
  std::vector<std::int64_t> asked;
  std::vector<int> stored(ids.size(), 0);
  stream.scatter<double>(
      2,
      [&](std::int64_t first, std::vector<double>& values) {
        asked.push_back(first);
        for (std::size_t k = 0; k < values.size() / 2; ++k)
          for (int c = 0; c < 2; ++c) values[2 * k + c] = valueOf(first + k, c);
      },
      [&](std::size_t i, const double* in) {
        ++stored[i];
        for (int c = 0; c < 2; ++c) EXPECT_EQ(in[c], valueOf(ids[i], c)) << ids[i];
      });
  for (const int times : stored) EXPECT_EQ(times, 1);
  if (comm->getRank() == 0) {
    EXPECT_EQ(asked.size(), 10u);
  }
}

TEST(RootStream, ScattersAnIndexToEveryRankThatHoldsIt) {
  // As the links a partition cuts are local to both their ends' owners.
  const auto comm = world();
  const std::int64_t count = 90;
  std::vector<std::int64_t> ids;
  for (std::int64_t id = 0; id < count; ++id)
    if (id % 3 == 0 || id % comm->getSize() == comm->getRank()) ids.push_back(id);
  const RootStream stream(comm, ids, count, 8);
  std::int64_t stored = 0, wrong = 0;
  stream.scatter<std::int64_t>(
      1,
      [](std::int64_t first, std::vector<std::int64_t>& values) {
        for (std::size_t k = 0; k < values.size(); ++k) values[k] = 7 * (first + k);
      },
      [&](std::size_t i, const std::int64_t* in) {
        ++stored;
        wrong += *in != 7 * ids[i];
      });
  EXPECT_EQ(stored, static_cast<std::int64_t>(ids.size()));
  EXPECT_EQ(wrong, 0);
}

TEST(RootStream, AFailingConsumerIsRaisedOnEveryRankAfterTheLastChunk) {
  const auto comm = world();
  const auto ids = dealtIds(400, *comm);
  const RootStream stream(comm, ids, 400, 50);
  int calls = 0;
  const auto gather = [&] {
    stream.gather<double>(
        1, [&](std::size_t i, double* out) { *out = valueOf(ids[i], 0); },
        [&](std::int64_t first, const std::vector<double>&) {
          ++calls;
          if (first == 100) throw OutputError("disk full at entry 100");
        });
  };
  try {
    gather();
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_STREQ(e.what(), "disk full at entry 100");
  }
  // No call after the failing one; the ranks then agree again (a later collective completes).
  if (comm->getRank() == 0) {
    EXPECT_EQ(calls, 3);
  }
  const RootStream again(comm, ids, 400, 50);
  EXPECT_EQ(again.size(), 400);
}

TEST(RootStream, RefusesIdsHeldTwiceOrMissing) {
  const auto comm = world();
  // A rank's own repeat, and an id beyond the total: every rank refuses alike.
  std::vector<std::int64_t> repeated = {0, 1, 1};
  if (comm->getRank() != 0) repeated.clear();
  EXPECT_THROW({ const RootStream refused(comm, repeated, 3); }, std::exception);
  std::vector<std::int64_t> beyond = {comm->getRank()};
  EXPECT_THROW({ const RootStream refused(comm, beyond, comm->getSize() - 1); }, std::exception);
  // Two ranks holding one id (and so another id held by none) is seen by the gather.
  if (comm->getSize() > 1) {
    std::vector<std::int64_t> ids = {comm->getRank() == 0 ? 0 : 1};
    if (comm->getRank() == 1) ids = {0};
    const RootStream stream(comm, ids, comm->getSize());
    EXPECT_THROW(stream.gather<double>(
                     1, [](std::size_t, double* out) { *out = 0; },
                     [](std::int64_t, const std::vector<double>&) {}),
                 std::exception);
  }
}

TEST(RootStream, AFileRankZeroCannotOpenFailsOnEveryRankAfterTheCollectiveBody) {
  const auto comm = world();
  const auto ids = dealtIds(200, *comm);
  const RootStream stream(comm, ids, 200, 16);
  const std::string folder = "/nonexistent-hooke-folder";
  int bodies = 0;
  EXPECT_THROW(writeFileOnRoot(*comm, folder + "/frame.vtu",
                               [&](std::ostream* out) {
                                 ++bodies;
                                 EXPECT_EQ(out, nullptr);
                                 stream.gather<double>(
                                     1, [](std::size_t, double* v) { *v = 1; },
                                     [](std::int64_t, const std::vector<double>&) {});
                               }),
               OutputError);
  EXPECT_EQ(bodies, 1);
}

TEST(RootStream, WritesAFileOfTheWholeArrayOnRankZero) {
  const auto comm = world();
  const std::int64_t count = 123;
  const auto ids = dealtIds(count, *comm);
  const RootStream stream(comm, ids, count, 10);
  const auto path = (std::filesystem::temp_directory_path() /
                     ("hooke-root-stream-" + std::to_string(comm->getSize()) + ".txt"))
                        .string();
  writeFileOnRoot(*comm, path, [&](std::ostream* out) {
    stream.gather<std::int64_t>(
        1, [&](std::size_t i, std::int64_t* v) { *v = 2 * ids[i]; },
        [&](std::int64_t, const std::vector<std::int64_t>& values) {
          for (const auto v : values) *out << v << '\n';
        });
  });
  if (comm->getRank() == 0) {
    std::ifstream in(path);
    std::int64_t k = 0;
    for (std::int64_t v; in >> v; ++k) ASSERT_EQ(v, 2 * k);
    EXPECT_EQ(k, count);
    std::filesystem::remove(path);
  }
}

}  // namespace
