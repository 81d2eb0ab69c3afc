#include "hooke/io/block_files.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/root_stream.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <array>
#include <memory>
#include <numeric>
#include <utility>

namespace hooke::io {

namespace {

using Reader = RecordReader;

/// Rank 0 opens the file and reads its count, which every rank is given.
std::int64_t openOnRoot(std::unique_ptr<Reader>& reader, const std::string& path, Reader::Kind kind,
                        std::int64_t numNodes, const Teuchos::Comm<int>& comm, Warnings* warnings) {
  long long count = 0;
  onRootOrThrow(comm, [&] {
    reader = std::make_unique<Reader>(path, kind, numNodes, warnings);
    count = reader->count();
  });
  Teuchos::broadcast(comm, 0, Teuchos::outArg(count));
  return count;
}

/// Collective: the values a record of rank 0's reader holds, on every rank.
int widthOf(const Reader* reader, const Teuchos::Comm<int>& comm) {
  int width = reader ? reader->width() : 0;
  Teuchos::broadcast(comm, 0, Teuchos::outArg(width));
  return width;
}

/// Collective: the values of this rank's records `ids` (each of them once) among `count`,
/// `width` a record, read by rank 0's reader a chunk at a time.
std::vector<double> scatterRecords(Reader* reader, const std::vector<std::int64_t>& ids,
                                   std::int64_t count, int width, const Teuchos::Comm<int>& comm) {
  const RootStream stream(Teuchos::rcpFromRef(comm), ids, count);
  std::vector<double> values(ids.size() * width);
  stream.scatter<double>(
      width,
      [&](std::int64_t, std::vector<double>& chunk) {
        reader->read(static_cast<std::int64_t>(chunk.size()) / width, chunk.data());
      },
      [&](std::size_t i, const double* in) { std::copy(in, in + width, &values[i * width]); });
  return values;
}

/// Collective: the values of this rank's block of `count` records.
std::vector<double> scatterRecords(Reader* reader, std::int64_t count, int width,
                                   const Teuchos::Comm<int>& comm) {
  const std::int64_t first = blockStart(count, comm.getSize(), comm.getRank());
  std::vector<std::int64_t> ids(blockStart(count, comm.getSize(), comm.getRank() + 1) - first);
  std::iota(ids.begin(), ids.end(), first);
  return scatterRecords(reader, ids, count, width, comm);
}

/// (i, j, record, line) a spring, as the holders of their lower nodes get them.
constexpr int kAsk = 4;

/// The repeats among the springs `held`: of each node pair, every spring but the first by
/// record (IBAMR keeps the first); by record.
std::vector<Reader::Repeat> repeatsAmong(const std::vector<std::int64_t>& held) {
  const std::size_t numHeld = held.size() / kAsk;
  const auto pairOf = [&](std::size_t a) {
    const std::int64_t i = held[kAsk * a], j = held[kAsk * a + 1];
    return std::make_pair(std::min(i, j), std::max(i, j));
  };
  std::vector<std::size_t> order(numHeld);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::make_pair(pairOf(a), held[kAsk * a + 2]) <
           std::make_pair(pairOf(b), held[kAsk * b + 2]);
  });
  std::vector<Reader::Repeat> repeats;
  for (std::size_t s = 1, first = 0; s < numHeld; ++s) {
    const std::size_t a = order[s], f = order[first];
    if (pairOf(a) != pairOf(f)) {
      first = s;
      continue;
    }
    repeats.push_back({held[kAsk * a + 2], held[kAsk * a], held[kAsk * a + 1],
                       static_cast<long>(held[kAsk * a + 3]),
                       static_cast<long>(held[kAsk * f + 3])});
  }
  std::sort(repeats.begin(), repeats.end(),
            [](const auto& a, const auto& b) { return a.record < b.record; });
  return repeats;
}

/// Collective: rank 0's reader ends its file, told of the first few of every rank's `repeats`
/// (each rank's by record) and of how many there are in all.
void finishWithRepeats(Reader* reader, const std::vector<Reader::Repeat>& repeats,
                       const Teuchos::Comm<int>& comm) {
  constexpr int kRepeat = 5;  // record, i, j, line, first line
  std::vector<std::int64_t> shown;
  for (std::size_t s = 0; s < repeats.size() && s < std::size_t{kWarningsShown}; ++s) {
    const auto& r = repeats[s];
    shown.insert(shown.end(), {r.record, r.i, r.j, r.line, r.firstLine});
  }
  std::vector<long long> counts(comm.getSize(), 0);
  counts[0] = static_cast<long long>(shown.size());
  shown = allToAll(comm, std::move(shown), counts);
  long long numRepeats = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<long long>(repeats.size()),
                     Teuchos::outArg(numRepeats));
  onRootOrThrow(comm, [&] {
    std::vector<Reader::Repeat> first;
    for (std::size_t s = 0; s + kRepeat <= shown.size(); s += kRepeat)
      first.push_back({shown[s], shown[s + 1], shown[s + 2], static_cast<long>(shown[s + 3]),
                       static_cast<long>(shown[s + 4])});
    std::sort(first.begin(), first.end(),
              [](const auto& a, const auto& b) { return a.record < b.record; });
    if (first.size() > std::size_t{kWarningsShown}) first.resize(kWarningsShown);
    reader->finish(first, numRepeats);
  });
}

/// Collective: this rank's block of a file of one record, `kind`, a node.
std::vector<double> readNodeRecords(const std::string& path, Reader::Kind kind,
                                    std::int64_t numNodes, const Teuchos::Comm<int>& comm) {
  std::unique_ptr<Reader> reader;
  openOnRoot(reader, path, kind, numNodes, comm, nullptr);
  auto values = scatterRecords(reader.get(), numNodes, kind == Reader::Kind::Masses ? 1 : 3, comm);
  onRootOrThrow(comm, [&] { reader->finish(); });
  return values;
}

}  // namespace

NetworkBlock readVertexBlock(const std::string& path, const Teuchos::Comm<int>& comm,
                             Warnings* warnings) {
  std::unique_ptr<Reader> reader;
  NetworkBlock block;
  block.whole.numNodes = openOnRoot(reader, path, Reader::Kind::Vertices, 0, comm, warnings);
  block.firstNode = blockStart(block.whole.numNodes, comm.getSize(), comm.getRank());
  block.positions = scatterRecords(reader.get(), block.whole.numNodes, 3, comm);
  onRootOrThrow(comm, [&] { reader->finish(); });
  return block;
}

void readMassBlock(const std::string& path, NetworkBlock& block, const Teuchos::Comm<int>& comm) {
  block.masses = readNodeRecords(path, Reader::Kind::Masses, block.whole.numNodes, comm);
}

void readVelocityBlock(const std::string& path, NetworkBlock& block,
                       const Teuchos::Comm<int>& comm) {
  block.velocities = readNodeRecords(path, Reader::Kind::Velocities, block.whole.numNodes, comm);
}

void readSpringBlock(const std::string& path, NetworkBlock& block, const Teuchos::Comm<int>& comm,
                     Warnings* warnings) {
  const int ranks = comm.getSize(), rank = comm.getRank();
  const std::int64_t numNodes = block.whole.numNodes;
  std::unique_ptr<Reader> reader;
  const std::int64_t count =
      openOnRoot(reader, path, Reader::Kind::Springs, numNodes, comm, warnings);
  constexpr int kWidth = 5;  // i j stiffness rest_length line
  std::vector<double> records = scatterRecords(reader.get(), count, kWidth, comm);
  const std::int64_t firstRecord = blockStart(count, ranks, rank);
  const auto numRecords = static_cast<std::int64_t>(records.size() / kWidth);
  const auto field = [&](std::int64_t r, int f) {
    return static_cast<std::int64_t>(records[kWidth * r + f]);
  };
  std::vector<char> keep(numRecords);
  for (std::int64_t r = 0; r < numRecords; ++r) keep[r] = field(r, 0) != field(r, 1);

  // Each spring between two nodes goes to the holder of its lower node.
  std::vector<std::int64_t> asks;
  asks.reserve(kAsk * numRecords);
  for (std::int64_t r = 0; r < numRecords; ++r)
    if (keep[r]) asks.insert(asks.end(), {field(r, 0), field(r, 1), firstRecord + r, field(r, 4)});
  std::vector<long long> counts;
  const auto lower = [&](std::size_t a) {
    return blockHolder(std::min(asks[kAsk * a], asks[kAsk * a + 1]), numNodes, ranks);
  };
  auto grouped = bucket(asks, kAsk, ranks, lower, counts);
  std::vector<std::int64_t>().swap(asks);
  const auto held = allToAll(comm, std::move(grouped), counts);

  auto repeats = repeatsAmong(held);

  // Every repeat back to the holder of its record, which leaves it out.
  std::vector<std::int64_t> dropped;
  counts.assign(ranks, 0);
  for (const auto& repeat : repeats) {
    ++counts[blockHolder(repeat.record, count, ranks)];
    dropped.push_back(repeat.record);  // by record, so by its holder
  }
  for (const std::int64_t record : allToAll(comm, std::move(dropped), counts))
    keep[record - firstRecord] = 0;

  // The springs kept, numbered in file order, to the blocks of the links: a rank's run of links
  // goes to the holders in increasing order.
  const auto kept = static_cast<long long>(std::count(keep.begin(), keep.end(), 1));
  long long upTo = 0, numLinks = 0;
  Teuchos::scan(comm, Teuchos::REDUCE_SUM, kept, Teuchos::outArg(upTo));
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, kept, Teuchos::outArg(numLinks));
  std::vector<std::int64_t> ends;
  std::vector<double> values;
  ends.reserve(2 * kept);
  values.reserve(2 * kept);
  counts.assign(ranks, 0);
  for (std::int64_t r = 0, link = upTo - kept; r < numRecords; ++r) {
    if (!keep[r]) continue;
    counts[blockHolder(link++, numLinks, ranks)] += 2;
    ends.insert(ends.end(), {field(r, 0), field(r, 1)});
    values.insert(values.end(), {records[kWidth * r + 2], records[kWidth * r + 3]});
  }
  std::vector<double>().swap(records);
  block.whole.numLinks = numLinks;
  block.firstLink = blockStart(numLinks, ranks, rank);
  block.linkNodes = allToAll(comm, std::move(ends), counts);
  values = allToAll(comm, std::move(values), counts);
  block.stiffness.resize(values.size() / 2);
  block.restLength.resize(values.size() / 2);
  for (std::size_t l = 0; l < block.stiffness.size(); ++l) {
    block.stiffness[l] = values[2 * l];
    block.restLength[l] = values[2 * l + 1];
  }

  finishWithRepeats(reader.get(), repeats, comm);
}

namespace {

/// Collective: `from` (`width` values an item, this rank's run of items first, first + 1, ...
/// of the whole's) sent to the holders of the items' blocks of `count` items, and appended to
/// `to`. A rank's run goes to the holders in increasing order and the runs lie in rank order,
/// so what arrives is in increasing order.
template <class T>
void sendOn(std::vector<T>&& from, std::int64_t first, std::int64_t count, int width,
            std::vector<T>& to, const Teuchos::Comm<int>& comm) {
  const int ranks = comm.getSize();
  std::vector<long long> counts(ranks, 0);
  const auto items = static_cast<std::int64_t>(from.size()) / width;
  for (std::int64_t a = 0; a < items; ++a) counts[blockHolder(first + a, count, ranks)] += width;
  const auto arrived = allToAll(comm, std::move(from), counts);
  to.insert(to.end(), arrived.begin(), arrived.end());
}

}  // namespace

NetworkBlock joinBlocks(std::vector<NetworkBlock>&& pieces, bool values,
                        const Teuchos::Comm<int>& comm) {
  const int ranks = comm.getSize(), rank = comm.getRank();
  NetworkBlock joined;
  for (const auto& piece : pieces) {
    joined.whole.numNodes += piece.whole.numNodes;
    joined.whole.numLinks += piece.whole.numLinks;
  }
  const std::int64_t numNodes = joined.whole.numNodes, numLinks = joined.whole.numLinks;
  joined.firstNode = blockStart(numNodes, ranks, rank);
  joined.firstLink = blockStart(numLinks, ranks, rank);
  const auto mine =
      static_cast<std::size_t>(blockStart(numNodes, ranks, rank + 1) - joined.firstNode);
  const auto mineLinks =
      static_cast<std::size_t>(blockStart(numLinks, ranks, rank + 1) - joined.firstLink);
  // Reserved, the arrays take memory only as they fill, while the pieces are let go.
  joined.positions.reserve(3 * mine);
  if (values) {
    joined.velocities.reserve(3 * mine);
    joined.masses.reserve(mine);
  }
  joined.linkNodes.reserve(2 * mineLinks);
  joined.stiffness.reserve(mineLinks);
  joined.restLength.reserve(mineLinks);
  // One piece, one array at a time: each arrives in increasing order after the pieces before.
  std::int64_t nodeBase = 0, linkBase = 0;
  for (auto& piece : pieces) {
    const std::int64_t node = nodeBase + piece.firstNode, link = linkBase + piece.firstLink;
    sendOn(std::move(piece.positions), node, numNodes, 3, joined.positions, comm);
    if (values) {
      sendOn(std::move(piece.velocities), node, numNodes, 3, joined.velocities, comm);
      sendOn(std::move(piece.masses), node, numNodes, 1, joined.masses, comm);
    }
    sendOn(std::move(piece.linkNodes), link, numLinks, 2, joined.linkNodes, comm);
    sendOn(std::move(piece.stiffness), link, numLinks, 1, joined.stiffness, comm);
    sendOn(std::move(piece.restLength), link, numLinks, 1, joined.restLength, comm);
    nodeBase += piece.whole.numNodes;
    linkBase += piece.whole.numLinks;
    piece = NetworkBlock();
  }
  return joined;
}

std::vector<double> readVertexRecords(const std::string& path,
                                      const std::vector<std::int64_t>& vertices,
                                      const std::function<void(std::int64_t)>& checkCount,
                                      const Teuchos::Comm<int>& comm, Warnings* warnings) {
  std::unique_ptr<Reader> reader;
  const std::int64_t count = openOnRoot(reader, path, Reader::Kind::Vertices, 0, comm, warnings);
  checkCount(count);
  auto positions = scatterRecords(reader.get(), vertices, count, 3, comm);
  onRootOrThrow(comm, [&] { reader->finish(); });
  return positions;
}

std::vector<double> readLinkDamping(const std::string& path, const std::vector<std::int64_t>& links,
                                    std::int64_t numLinks, const Teuchos::Comm<int>& comm) {
  std::unique_ptr<Reader> reader;
  const std::int64_t count =
      openOnRoot(reader, path, Reader::Kind::Damping, numLinks, comm, nullptr);
  auto values = scatterRecords(reader.get(), links, count, 1, comm);
  onRootOrThrow(comm, [&] { reader->finish(); });
  return values;
}

namespace {

/// Collective: rank 0 opens the file of records in `reader`, and every rank is sent its block.
RecordBlock openRecordBlock(std::unique_ptr<Reader>& reader, const std::string& path,
                            Reader::Kind kind, std::int64_t numNodes,
                            const Teuchos::Comm<int>& comm, Warnings* warnings) {
  RecordBlock block;
  block.count = openOnRoot(reader, path, kind, numNodes, comm, warnings);
  block.width = widthOf(reader.get(), comm);
  block.first = blockStart(block.count, comm.getSize(), comm.getRank());
  block.values = scatterRecords(reader.get(), block.count, block.width, comm);
  return block;
}

}  // namespace

RecordBlock readRecordBlock(const std::string& path, Reader::Kind kind, std::int64_t numNodes,
                            const Teuchos::Comm<int>& comm, Warnings* warnings) {
  std::unique_ptr<Reader> reader;
  RecordBlock block = openRecordBlock(reader, path, kind, numNodes, comm, warnings);
  onRootOrThrow(comm, [&] { reader->finish(); });
  return block;
}

OwnedRecords::OwnedRecords(const std::string& path, Reader::Kind kind, std::int64_t numNodes,
                           const Teuchos::Comm<int>& comm, const OwnerLookup& owners,
                           Warnings* warnings)
    : comm_(comm) {
  RecordBlock read = openRecordBlock(reader_, path, kind, numNodes, comm, warnings);
  count_ = read.count;
  const int width = width_ = read.width;
  const std::int64_t firstRecord = read.first;
  std::vector<double> block = std::move(read.values);
  const auto numRecords = static_cast<std::int64_t>(block.size()) / width;
  std::vector<std::int64_t> nodes(numRecords);
  for (std::int64_t r = 0; r < numRecords; ++r)
    nodes[r] = static_cast<std::int64_t>(block[width * r]);
  const std::vector<int> owner = owners(nodes);
  // Each record, with its index, to the owner of its node; the blocks lie in rank order, so what
  // arrives is in file order.
  const int wide = width + 1;
  std::vector<double> tagged;
  tagged.reserve(wide * numRecords);
  for (std::int64_t r = 0; r < numRecords; ++r) {
    tagged.insert(tagged.end(), block.begin() + width * r, block.begin() + width * (r + 1));
    tagged.push_back(static_cast<double>(firstRecord + r));
  }
  std::vector<double>().swap(block);
  std::vector<long long> counts;
  auto grouped = bucket(
      tagged, wide, comm.getSize(), [&](std::size_t r) { return owner[r]; }, counts);
  std::vector<double>().swap(tagged);
  const auto mine = allToAll(comm, std::move(grouped), counts);
  const std::size_t numMine = mine.size() / wide;
  values_.reserve(width * numMine);
  records_.reserve(numMine);
  for (std::size_t r = 0; r < numMine; ++r) {
    values_.insert(values_.end(), mine.begin() + wide * r, mine.begin() + wide * r + width);
    records_.push_back(static_cast<std::int64_t>(mine[wide * r + width]));
  }
}

OwnedRecords::~OwnedRecords() = default;

void OwnedRecords::finish(const std::vector<Reader::Repeat>& repeats) {
  finishWithRepeats(reader_.get(), repeats, comm_);
}

}  // namespace hooke::io