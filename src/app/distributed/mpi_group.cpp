// The render group on MPI: every rank of MPI_COMM_WORLD (the only file that calls MPI).
// Only the thread that runs main() calls MPI (MPI_THREAD_FUNNELED), between the passes; the
// render threads never do.
#define OMPI_SKIP_MPICXX 1  // the C API only: no libmpi_cxx
#define MPICH_SKIP_MPICXX 1
#include "join.h"
#include "launch.h"
#include <algorithm>
#include <climits>
#include <cstdlib>
#include <mpi.h>
#include <stdexcept>

namespace lp::app {

namespace {

// Bodies can be larger than an MPI count (int) of doubles: a 65536 x 65536 film's pass is
// 2^35 of them. They travel in chunks of this many.
constexpr size_t ChunkDoubles = size_t(1) << 27;
enum Tag { HeaderTag = 1, BodyTag = 2 };

class MpiGroup final : public RenderGroup {
 public:
  MpiGroup() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    // Our own communicator, so that no library's messages can meet ours.
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
    char name[MPI_MAX_PROCESSOR_NAME] = {};
    int length = 0;
    MPI_Get_processor_name(name, &length);
    host_.assign(name, size_t(std::max(0, length)));
  }
  ~MpiGroup() override {
    MPI_Comm_free(&comm_);
    MPI_Finalize();
  }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::string describeRank() const override {
    return "rank " + std::to_string(rank_) + " of " + std::to_string(size_) + " on " + host_;
  }

  void gatherAtRoot(const Parcel& mine, const std::function<void(int, const Parcel&)>& atRoot) override {
    // The header says whether a body follows (its fifth number), so that a rank without a pass
    // this round sends 40 bytes, not a film.
    int64_t header[5];
    if (rank_ != 0) {
      std::copy(mine.header.begin(), mine.header.end(), header);
      header[4] = mine.withBody;
      MPI_Send(header, 5, MPI_INT64_T, 0, HeaderTag, comm_);
      if (mine.withBody) sendChunked(mine.body, 0);
      return;
    }
    atRoot(0, mine);
    // Received one rank after the other in rank order: rank 0 adds each pass as it arrives, so
    // it holds one film of another rank at a time.
    received_.body.resize(mine.body.size());
    for (int r = 1; r < size_; ++r) {
      MPI_Recv(header, 5, MPI_INT64_T, r, HeaderTag, comm_, MPI_STATUS_IGNORE);
      std::copy(header, header + 4, received_.header.begin());
      received_.withBody = header[4] != 0;
      if (received_.withBody) receiveChunked(received_.body, r);
      atRoot(r, received_);
    }
  }

  void broadcastFromRoot(std::vector<int64_t>& values) override {
    MPI_Bcast(values.data(), int(values.size()), MPI_INT64_T, 0, comm_);
  }
  void sumOverRanks(std::vector<int64_t>& values) override {
    MPI_Allreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_INT64_T, MPI_SUM, comm_);
  }
  void maxOverRanks(std::vector<int64_t>& values) override {
    MPI_Allreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_INT64_T, MPI_MAX, comm_);
  }
  void sumAtRoot(std::vector<double>& values) override {
    for (size_t at = 0; at < values.size(); at += ChunkDoubles) {
      const int n = int(std::min(ChunkDoubles, values.size() - at));
      if (rank_ == 0) MPI_Reduce(MPI_IN_PLACE, values.data() + at, n, MPI_DOUBLE, MPI_SUM, 0, comm_);
      else MPI_Reduce(values.data() + at, nullptr, n, MPI_DOUBLE, MPI_SUM, 0, comm_);
    }
  }
  [[noreturn]] void abortAll(int exitCode) override {
    MPI_Abort(comm_, exitCode);
    std::exit(exitCode);  // MPI_Abort does not return; this keeps [[noreturn]] true regardless
  }

 private:
  void sendChunked(const std::vector<double>& body, int to) {
    for (size_t at = 0; at < body.size(); at += ChunkDoubles)
      MPI_Send(body.data() + at, int(std::min(ChunkDoubles, body.size() - at)), MPI_DOUBLE, to, BodyTag, comm_);
  }
  void receiveChunked(std::vector<double>& body, int from) {
    for (size_t at = 0; at < body.size(); at += ChunkDoubles)
      MPI_Recv(body.data() + at, int(std::min(ChunkDoubles, body.size() - at)), MPI_DOUBLE, from, BodyTag, comm_,
               MPI_STATUS_IGNORE);
  }

  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  std::string host_;
  Parcel received_;
};

}  // namespace

Membership joinRenderGroup() {
  if (!launchEnvironment().underLauncher) return Membership();
  return Membership(std::make_unique<MpiGroup>());
}

}  // namespace lp::app
