#include "mpi.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <vector>

#include "core/error.hpp"
#include "io/mesh_io.hpp"

#ifdef ANISO_MPI
#include <mpi.h>
#endif

namespace aniso::cli {

namespace {

MpiWorld world;

#ifdef ANISO_MPI
enum Tag : int { kTagPart = 1, kTagResult = 2, kTagError = 3, kTagDone = 4, kTagWrite = 5 };

/// A flat byte buffer: what travels between ranks (a part and its counts, or a message).
class Buffer {
 public:
  template <class T>
  void put(const std::vector<T>& v) {
    put_value(static_cast<std::uint64_t>(v.size()));
    const auto* p = reinterpret_cast<const char*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(T));
  }
  template <class T>
  void put_value(const T& x) {
    const auto* p = reinterpret_cast<const char*>(&x);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <class T>
  void get(std::vector<T>& v) {
    std::uint64_t n = 0;
    get_value(n);
    ANISO_CHECK(at_ + n * sizeof(T) <= bytes_.size(), "MPI message shorter than its contents");
    v.resize(n);
    if (n) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }
  template <class T>
  void get_value(T& x) {
    ANISO_CHECK(at_ + sizeof(T) <= bytes_.size(), "MPI message shorter than its contents");
    std::memcpy(&x, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
  }
  std::vector<char>& bytes() { return bytes_; }

 private:
  std::vector<char> bytes_;
  size_t at_ = 0;
};

void put_part(Buffer& b, const MeshPart& p) {
  const Mesh& m = p.mesh;
  b.put_value(m.dim);
  b.put(m.xyz), b.put(m.vertex_ref), b.put(m.vertex_tags);
  b.put(m.edges), b.put(m.edge_ref), b.put(m.edge_tags);
  b.put(m.triangles), b.put(m.triangle_ref), b.put(m.triangle_tags);
  b.put(m.tetrahedra), b.put(m.tetrahedron_ref), b.put(m.tetrahedron_tags);
  b.put(p.metric);
}

MeshPart get_part(Buffer& b) {
  MeshPart p;
  Mesh& m = p.mesh;
  b.get_value(m.dim);
  b.get(m.xyz), b.get(m.vertex_ref), b.get(m.vertex_tags);
  b.get(m.edges), b.get(m.edge_ref), b.get(m.edge_tags);
  b.get(m.triangles), b.get(m.triangle_ref), b.get(m.triangle_tags);
  b.get(m.tetrahedra), b.get(m.tetrahedron_ref), b.get(m.tetrahedron_tags);
  b.get(p.metric);
  return p;
}

void put_counts(Buffer& b, const AdaptResult& r) {
  for (const OpCounts* c : {&r.split, &r.collapse, &r.swap, &r.smooth}) b.put_value(c->n);
  b.put_value(r.passes), b.put_value(r.converged), b.put_value(r.hit_max_cells);
}

void add_counts(Buffer& b, AdaptResult& into) {
  AdaptResult r;
  for (OpCounts* c : {&r.split, &r.collapse, &r.swap, &r.smooth}) b.get_value(c->n);
  b.get_value(r.passes), b.get_value(r.converged), b.get_value(r.hit_max_cells);
  aniso::add_counts(into, r);
}

void send(Buffer& b, int to, int tag) {
  // a part of a large run passes 2 GiB: sent in pieces of at most 1 GiB, the size first
  std::vector<char>& bytes = b.bytes();
  std::uint64_t n = bytes.size();
  MPI_Send(&n, 1, MPI_UINT64_T, to, tag, MPI_COMM_WORLD);
  for (std::uint64_t at = 0; at < n; at += 1u << 30) {
    const int piece = static_cast<int>(std::min<std::uint64_t>(n - at, 1u << 30));
    MPI_Send(bytes.data() + at, piece, MPI_BYTE, to, tag, MPI_COMM_WORLD);
  }
}

/// The next message from `from` (any tag): its tag, its bytes in `b`.
int receive(Buffer& b, int from) {
  std::uint64_t n = 0;
  MPI_Status st;
  MPI_Recv(&n, 1, MPI_UINT64_T, from, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
  const int tag = st.MPI_TAG;
  b.bytes().resize(n);
  for (std::uint64_t at = 0; at < n; at += 1u << 30) {
    const int piece = static_cast<int>(std::min<std::uint64_t>(n - at, 1u << 30));
    MPI_Recv(b.bytes().data() + at, piece, MPI_BYTE, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }
  return tag;
}
#endif

}  // namespace

const MpiWorld& mpi_world() { return world; }

std::string rank_file_path(const std::string& output, int rank) {
  const auto slash = output.find_last_of('/');
  const auto dot = output.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return output + "." + std::to_string(rank);
  return output.substr(0, dot) + "." + std::to_string(rank) + output.substr(dot);
}

#ifdef ANISO_MPI
void mpi_start(int* argc, char*** argv) {
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE")) return;
  MPI_Init(argc, argv);
  world.active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
}

void mpi_finish() {
  if (world.active) MPI_Finalize();
}

int mpi_abort(int code) {
  if (world.active && world.size > 1) {
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  return code;
}

PartAdapter mpi_part_adapter() {
  return [](std::vector<MeshPart>& parts, const AdaptToMetricOptions& options, AdaptResult& counts) {
    const int k = static_cast<int>(parts.size());
    ANISO_CHECK(k == world.size, "one part per rank");
    for (int r = 1; r < k; ++r) {
      Buffer b;
      put_part(b, parts[r]);
      send(b, r, kTagPart);
      parts[r] = MeshPart{};  // rank 0 holds only its own part meanwhile
    }
    adapt_one_part(parts[0], options, counts);
    for (int r = 1; r < k; ++r) {
      Buffer b;
      const int tag = receive(b, r);
      if (tag == kTagError) {
        std::vector<char> what;
        b.get(what);
        throw InputError("rank " + std::to_string(r), 0, std::string(what.begin(), what.end()));
      }
      parts[r] = get_part(b);
      add_counts(b, counts);
    }
  };
}

int mpi_worker(const AdaptToMetricOptions& options, const std::string& rank_file) {
  MeshPart mine;  // this rank's part of the result (--rank-files)
  for (;;) {
    Buffer in;
    const int tag = receive(in, 0);
    if (tag == kTagDone) break;
    if (tag == kTagWrite) {
      mine = get_part(in);
      continue;
    }
    MeshPart part = get_part(in);
    Buffer out;
    try {
      AdaptResult counts;
      counts.converged = true;
      adapt_one_part(part, options, counts);
      put_part(out, part);
      put_counts(out, counts);
      send(out, 0, kTagResult);
    } catch (const std::exception& e) {
      // the message goes to rank 0, which ends the run with it
      const std::string what = e.what();
      Buffer err;
      err.put(std::vector<char>(what.begin(), what.end()));
      send(err, 0, kTagError);
      continue;
    }
  }
  if (!rank_file.empty() && mine.mesh.n_cells() > 0) write_mesh(rank_file, mine.mesh);
  return 0;
}

void mpi_release_workers(const std::vector<MeshPart>* parts) {
  for (int r = 1; r < world.size; ++r) {
    if (parts && r < static_cast<int>(parts->size())) {
      Buffer b;
      put_part(b, (*parts)[r]);
      send(b, r, kTagWrite);
    }
    Buffer b;
    send(b, r, kTagDone);
  }
}
#else
void mpi_start(int*, char***) {}
void mpi_finish() {}
int mpi_abort(int code) { return code; }
PartAdapter mpi_part_adapter() { return adapt_parts_in_turn; }
int mpi_worker(const AdaptToMetricOptions&, const std::string&) { return 0; }
void mpi_release_workers(const std::vector<MeshPart>*) {}
#endif

}  // namespace aniso::cli
