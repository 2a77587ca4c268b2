// The processes that render one image together (distributed rendering over MPI,
// docs/distributed.md), as the render loop and the command line see them. The core knows no MPI:
// src/app/distributed/ implements this interface on MPI, and a process alone is the group of one
// (soloGroup()), whose exchanges hand its own data back. So a single process runs the same
// loop as every rank of a distributed render.
//
// Every call is collective: all ranks make the same calls in the same order, from the thread
// that started the render (never from inside a parallel loop).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace lp {

// What one rank sends to rank 0 after a round: a small header, and a body (one pass's film)
// that travels only when `withBody` is set.
struct Parcel {
  std::array<int64_t, 4> header{};
  bool withBody = false;
  std::vector<double> body;
};

class RenderGroup {
 public:
  virtual ~RenderGroup() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // "rank 2 of 4 on node7" for messages (empty for the group of one).
  virtual std::string describeRank() const = 0;

  // Rank 0 gets every rank's parcel in rank order, its own first, each handed to `atRoot` (the
  // parcel it is handed lives only during the call); the other ranks send theirs. Bodies that
  // travel have the same length on every rank.
  virtual void gatherAtRoot(const Parcel& mine, const std::function<void(int rank, const Parcel&)>& atRoot) = 0;
  // Rank 0's values replace every other rank's (same length on every rank).
  virtual void broadcastFromRoot(std::vector<int64_t>& values) = 0;
  // Element-wise sum or maximum over the ranks, the result on every rank.
  virtual void sumOverRanks(std::vector<int64_t>& values) = 0;
  virtual void maxOverRanks(std::vector<int64_t>& values) = 0;
  // Element-wise sum over the ranks, the result on rank 0 (others keep theirs).
  virtual void sumAtRoot(std::vector<double>& values) = 0;
  // Ends every rank's process now. Only for an error after the ranks parted ways (one rank threw
  // during a render while the others wait for it), where nothing else can stop the others.
  [[noreturn]] virtual void abortAll(int exitCode) = 0;
};

// The group of one process: rank 0 of 1.
RenderGroup& soloGroup();

}  // namespace lp
