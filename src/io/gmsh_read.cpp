// Gmsh MSH reader: 4.1 and 2.2, ASCII and binary, in one forward pass over the sections.
//
// The file is read into raw arrays first (node tags and coordinates, elements with their node
// tags and entity / physical tags, node data with node tags); refs and indices are resolved at
// the end, once every section that can influence them ($PhysicalNames, $Entities) has been seen.
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include "core/error.hpp"
#include "io/gmsh.hpp"
#include "io/medit_detail.hpp"
#include "io/reader.hpp"

namespace aniso {

namespace {

using io_detail::Reader;
using io_detail::warn;

/// Nodes per element for the Gmsh element types up to 31 (0 = unknown).
int gmsh_nodes_per_element(int type) {
  static constexpr int kNodes[32] = {0,  2,  3,  4,  4,  8,  6,  5,  3,  6,  9,
                                     10, 27, 18, 14, 1,  8,  20, 15, 13, 9,  10,
                                     12, 15, 15, 21, 4,  5,  6,  20, 35, 56};
  return type >= 0 && type < 32 ? kNodes[type] : 0;
}

/// Kind of the element types we keep: 0 point, 1 line, 2 triangle, 3 tetrahedron, -1 other.
int kept_kind(int type) {
  switch (type) {
    case 15: return 0;
    case 1: return 1;
    case 2: return 2;
    case 4: return 3;
    default: return -1;
  }
}

constexpr const char* kKindName[4] = {"point", "line", "triangle", "tetrahedron"};

/// Node tag -> index, dense when the tags are compact enough, hashed otherwise.
class NodeMap {
 public:
  void build(const std::vector<std::uint64_t>& tags, const std::string& path) {
    std::uint64_t max = 0;
    for (std::uint64_t t : tags) max = std::max(max, t);
    dense_.clear();
    sparse_.clear();
    use_dense_ = max <= 2 * static_cast<std::uint64_t>(tags.size()) + 1024;
    if (use_dense_) dense_.assign(max + 1, kNone);
    for (std::size_t i = 0; i < tags.size(); ++i) {
      const Index idx = static_cast<Index>(i);
      bool fresh;
      if (use_dense_) {
        fresh = dense_[tags[i]] == kNone;
        dense_[tags[i]] = idx;
      } else {
        fresh = sparse_.emplace(tags[i], idx).second;
      }
      if (!fresh)
        throw InputError(path, 0, "$Nodes: node tag " + std::to_string(tags[i]) + " appears twice");
    }
  }
  Index find(std::uint64_t tag) const {
    if (use_dense_) return tag < dense_.size() ? dense_[tag] : kNone;
    const auto it = sparse_.find(tag);
    return it == sparse_.end() ? kNone : it->second;
  }

 private:
  bool use_dense_ = true;
  std::vector<Index> dense_;
  std::unordered_map<std::uint64_t, Index> sparse_;
};

struct RawKind {
  std::vector<Index> nodes;  ///< 0-based, already mapped
  std::vector<int> entity;   ///< elementary tag
  std::vector<int> physical; ///< 2.2 physical tag (0 = none); unused in 4.1
};

struct RawField {
  std::string name;
  int ncomp = 0;
  long line = 0;
  std::vector<Index> nodes;
  std::vector<double> values;
};

class GmshReader {
 public:
  GmshReader(const std::string& path, const io_detail::FileData& data,
             std::vector<std::string>* warnings)
      : r_(path, data), warnings_(warnings) {}

  GmshFile read();

 private:
  [[noreturn]] void fail(const std::string& msg) const {
    if (binary_) r_.fail_at_byte(msg);
    r_.fail(msg);
  }
  std::uint64_t size_value(const char* what) {
    if (binary_) return r_.u64();
    const long long v = r_.integer(what);
    if (v < 0) fail(std::string(what) + " is negative: " + std::to_string(v));
    return static_cast<std::uint64_t>(v);
  }
  int int_value(const char* what) {
    if (binary_) return r_.i32();
    const long long v = r_.integer(what);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      fail(std::string(what) + " does not fit in 32 bits: " + std::to_string(v));
    return static_cast<int>(v);
  }
  double real_value(const char* what) { return binary_ ? r_.f64() : r_.real(what); }
  /// Checks an announced count against the bytes left (`bytes` per entry in binary, `tokens`
  /// per entry in ASCII).
  void check_count(std::uint64_t n, std::size_t bytes, std::size_t tokens, const char* what) {
    const std::uint64_t cap =
        binary_ ? r_.remaining() / bytes : (r_.remaining() + 1) / (2 * tokens);
    if (n > cap)
      fail(std::string(what) + ": count " + std::to_string(n) +
           " is more than the rest of the file can hold (truncated or garbled file)");
    if (n > static_cast<std::uint64_t>(std::numeric_limits<Index>::max()))
      fail(std::string(what) + ": count " + std::to_string(n) + " exceeds the 32-bit index limit");
  }
  void expect_end(const std::string& section) {
    const std::string want = "$End" + section.substr(1);
    const std::string_view tok = r_.word();
    if (tok != want)
      r_.fail("expected " + want + ", found '" + std::string(tok.substr(0, 40)) +
              "' (section content longer than announced?)");
  }
  Index node_index(std::uint64_t tag, const char* kind, std::uint64_t element) {
    const Index v = nodes_.find(tag);
    if (v == kNone)
      fail(std::string(kind) + " element " + std::to_string(element) + ": node tag " +
           std::to_string(tag) + " is not defined in $Nodes");
    return v;
  }

  void section_format();
  void section_physical_names();
  void section_entities();
  void section_nodes4();
  void section_nodes2();
  void store_node(std::uint64_t tag, const double* p);
  void section_elements4();
  void section_elements2_ascii();
  void section_elements2_binary();
  void store_element(int type, std::uint64_t tag, const std::uint64_t* node_tags, int entity,
                     int physical);
  void count_skipped(int type, std::uint64_t n) { skipped_[type] += n; }
  void section_node_data();
  void skip_section(const std::string& name);
  GmshFile assemble();
  int ref_of(int kind, std::size_t e) const;

  Reader r_;
  std::vector<std::string>* warnings_;
  bool binary_ = false;
  int major_ = 0;
  std::vector<std::uint64_t> node_tags_;
  std::vector<double> xyz_;  ///< 3 per node
  NodeMap nodes_;
  RawKind kinds_[4];
  std::map<int, std::uint64_t> skipped_;  ///< element type -> count
  std::map<std::pair<int, int>, int> entity_physical_;  ///< (dim, tag) -> first physical tag
  std::map<std::pair<int, int>, std::string> names_;   ///< (dim, physical tag) -> name
  bool any_physical_ = false;
  std::vector<RawField> fields_;
};

void GmshReader::section_format() {
  const std::string_view ver = r_.word();
  if (ver.size() < 3 || (ver.substr(0, 2) != "2." && ver.substr(0, 2) != "4."))
    r_.fail("MSH version '" + std::string(ver.substr(0, 20)) +
            "' is not supported (need 2.2 or 4.1; convert with: gmsh in.msh -save -format msh41)");
  if (ver.substr(0, 2) == "4." && ver != "4.1")
    r_.fail("MSH version " + std::string(ver) +
            " is not supported (need 4.1 or 2.2; convert with: gmsh in.msh -save -format msh41)");
  major_ = ver[0] - '0';
  const long long type = r_.integer("file type");
  const long long data_size = r_.integer("data size");
  if (type != 0 && type != 1) r_.fail("file type " + std::to_string(type) + " is not 0 or 1");
  if (type == 1) {
    if (data_size != 8) r_.fail("binary data size " + std::to_string(data_size) + " is not 8");
    r_.skip_one_newline();
    r_.need(4, "the endianness word");
    const std::int32_t one = r_.i32();
    if (one == 16777216)
      r_.set_swap(true);
    else if (one != 1)
      r_.fail_at_byte("bad binary header: endianness word is " + std::to_string(one) +
                      ", not 1");
    binary_ = true;
  }
}

void GmshReader::section_physical_names() {
  // Always ASCII. Its presence says the refs are physical tags; the names are kept.
  any_physical_ = true;
  const long long n = r_.integer("number of physical names");
  if (n < 0 || n > static_cast<long long>(r_.remaining())) r_.fail("bad number of physical names");
  for (long long i = 0; i < n; ++i) {
    const int dim = static_cast<int>(r_.integer("physical dimension"));
    const int tag = static_cast<int>(r_.integer("physical tag"));
    std::string name(r_.word());
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
    names_[{dim, tag}] = name;
  }
}

void GmshReader::section_entities() {
  if (binary_) r_.skip_one_newline();
  std::uint64_t counts[4];
  for (auto& c : counts) c = size_value("number of entities");
  for (int dim = 0; dim < 4; ++dim) {
    check_count(counts[dim], 4 + 24 + 8, 5, "$Entities");
    for (std::uint64_t e = 0; e < counts[dim]; ++e) {
      const int tag = int_value("entity tag");
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) real_value("entity coordinate");
      const std::uint64_t nphys = size_value("number of physical tags");
      check_count(nphys, 4, 1, "$Entities physical tags");
      for (std::uint64_t p = 0; p < nphys; ++p) {
        const int phys = int_value("physical tag");
        if (p == 0) entity_physical_[{dim, tag}] = phys;
        any_physical_ = true;
      }
      if (dim > 0) {
        const std::uint64_t nb = size_value("number of bounding entities");
        check_count(nb, 4, 1, "$Entities bounding entities");
        for (std::uint64_t b = 0; b < nb; ++b) int_value("bounding entity");
      }
    }
  }
}

void GmshReader::store_node(std::uint64_t tag, const double* p) {
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(p[k]))
      fail("node " + std::to_string(tag) + ": coordinate " + std::to_string(k + 1) +
           " is not finite");
  node_tags_.push_back(tag);
  xyz_.insert(xyz_.end(), p, p + 3);
}

void GmshReader::section_nodes4() {
  if (binary_) r_.skip_one_newline();
  const std::uint64_t nblocks = size_value("number of node blocks");
  const std::uint64_t total = size_value("number of nodes");
  size_value("min node tag");
  size_value("max node tag");
  check_count(total, 32, 4, "$Nodes");
  check_count(nblocks, 20, 4, "$Nodes blocks");
  node_tags_.reserve(node_tags_.size() + total);
  xyz_.reserve(xyz_.size() + 3 * total);
  std::vector<std::uint64_t> tags;
  for (std::uint64_t b = 0; b < nblocks; ++b) {
    const int entity_dim = int_value("entity dimension");
    int_value("entity tag");
    const int parametric = int_value("parametric flag");
    const std::uint64_t n = size_value("nodes in block");
    const int extra = parametric ? std::max(0, std::min(entity_dim, 3)) : 0;
    check_count(n, 8 + 8 * (3 + extra), 4 + extra, "$Nodes block");
    tags.resize(n);
    for (auto& t : tags) t = size_value("node tag");
    for (std::uint64_t i = 0; i < n; ++i) {
      double p[3];
      for (double& c : p) c = real_value("node coordinate");
      for (int k = 0; k < extra; ++k) real_value("parametric coordinate");
      store_node(tags[i], p);
    }
  }
  nodes_.build(node_tags_, r_.path());
}

void GmshReader::section_nodes2() {
  const long long n = r_.integer("number of nodes");
  if (n < 0) r_.fail("$Nodes: negative count " + std::to_string(n));
  if (binary_) r_.skip_one_newline();
  check_count(static_cast<std::uint64_t>(n), 28, 4, "$Nodes");
  node_tags_.reserve(node_tags_.size() + n);
  xyz_.reserve(xyz_.size() + 3 * n);
  for (long long i = 0; i < n; ++i) {
    const long long tag = binary_ ? r_.i32() : r_.integer("node tag");
    if (tag < 0) fail("$Nodes: negative node tag " + std::to_string(tag));
    double p[3];
    for (double& c : p) c = real_value("node coordinate");
    store_node(static_cast<std::uint64_t>(tag), p);
  }
  nodes_.build(node_tags_, r_.path());
}

void GmshReader::store_element(int type, std::uint64_t tag, const std::uint64_t* node_tags,
                               int entity, int physical) {
  const int kind = kept_kind(type);
  if (kind < 0) return;  // the callers skip the other types first; this keeps the index provably in range
  RawKind& k = kinds_[kind];
  const int nn = gmsh_nodes_per_element(type);
  for (int j = 0; j < nn; ++j) k.nodes.push_back(node_index(node_tags[j], kKindName[kind], tag));
  k.entity.push_back(entity);
  k.physical.push_back(physical);
}

void GmshReader::section_elements4() {
  if (binary_) r_.skip_one_newline();
  const std::uint64_t nblocks = size_value("number of element blocks");
  const std::uint64_t total = size_value("number of elements");
  size_value("min element tag");
  size_value("max element tag");
  check_count(total, 16, 2, "$Elements");
  check_count(nblocks, 20, 4, "$Elements blocks");
  std::uint64_t tags[64];
  for (std::uint64_t b = 0; b < nblocks; ++b) {
    int_value("entity dimension");
    const int entity = int_value("entity tag");
    const int type = int_value("element type");
    const std::uint64_t n = size_value("elements in block");
    const int nn = gmsh_nodes_per_element(type);
    if (nn == 0 && binary_) fail("unsupported element type " + std::to_string(type));
    if (kept_kind(type) < 0) {
      count_skipped(type, n);
      if (binary_) {
        check_count(n, 8 * (nn + 1), nn + 1, "$Elements block");
        r_.seek(r_.pos() + n * 8 * (nn + 1));
      } else {
        // one element per line, at least a tag and its newline: a count beyond the file's rest
        // would otherwise spin skip_line at its end (a fuzzed file asked for 10^17 lines)
        check_count(n, 8, 1, "$Elements block");
        r_.skip_line();  // one element per line: skip without knowing the node count
        for (std::uint64_t i = 0; i < n; ++i) r_.skip_line();
      }
      continue;
    }
    check_count(n, 8 * (nn + 1), nn + 1, "$Elements block");
    for (std::uint64_t i = 0; i < n; ++i) {
      for (int j = 0; j <= nn; ++j) tags[j] = size_value("element node tag");
      store_element(type, tags[0], tags + 1, entity, 0);
    }
  }
}

void GmshReader::section_elements2_ascii() {
  const long long n = r_.integer("number of elements");
  if (n < 0) r_.fail("$Elements: negative count " + std::to_string(n));
  check_count(static_cast<std::uint64_t>(n), 1, 4, "$Elements");
  std::uint64_t nodes[64];
  for (long long i = 0; i < n; ++i) {
    const long long tag = r_.integer("element tag");
    const int type = static_cast<int>(r_.integer("element type"));
    const long long ntags = r_.integer("number of element tags");
    if (ntags < 0 || ntags > 64) r_.fail("bad number of element tags " + std::to_string(ntags));
    int elem_tags[2] = {0, 0};
    for (long long t = 0; t < ntags; ++t) {
      const long long v = r_.integer("element tag value");
      if (t < 2) elem_tags[t] = static_cast<int>(v);
    }
    if (kept_kind(type) < 0) {
      count_skipped(type, 1);
      r_.skip_line();
      continue;
    }
    for (int j = 0; j < gmsh_nodes_per_element(type); ++j) {
      const long long v = r_.integer("element node tag");
      nodes[j] = v < 0 ? std::numeric_limits<std::uint64_t>::max() : static_cast<std::uint64_t>(v);
    }
    if (elem_tags[0] != 0) any_physical_ = true;
    store_element(type, static_cast<std::uint64_t>(tag), nodes, elem_tags[1], elem_tags[0]);
  }
}

void GmshReader::section_elements2_binary() {
  const long long n = r_.integer("number of elements");
  if (n < 0) r_.fail("$Elements: negative count " + std::to_string(n));
  r_.skip_one_newline();
  check_count(static_cast<std::uint64_t>(n), 8, 1, "$Elements");
  std::vector<std::int32_t> buf;
  std::uint64_t nodes[64];
  for (long long done = 0; done < n;) {
    const int type = r_.i32();
    const std::int32_t follow = r_.i32();
    const std::int32_t ntags = r_.i32();
    const int nn = gmsh_nodes_per_element(type);
    if (nn == 0) fail("unsupported element type " + std::to_string(type));
    if (follow < 0 || follow > n - done || ntags < 0 || ntags > 64)
      fail("garbled element block header (" + std::to_string(follow) + " elements, " +
           std::to_string(ntags) + " tags)");
    const std::size_t per = 1 + ntags + nn;
    check_count(static_cast<std::uint64_t>(follow), 4 * per, per, "$Elements block");
    buf.resize(per);
    for (std::int32_t e = 0; e < follow; ++e) {
      for (auto& v : buf) v = r_.i32();
      if (kept_kind(type) < 0) {
        count_skipped(type, 1);
        continue;
      }
      for (int j = 0; j < nn; ++j)
        nodes[j] = buf[1 + ntags + j] < 0 ? std::numeric_limits<std::uint64_t>::max()
                                          : static_cast<std::uint64_t>(buf[1 + ntags + j]);
      const int phys = ntags > 0 ? buf[1] : 0;
      if (phys != 0) any_physical_ = true;
      store_element(type, static_cast<std::uint64_t>(buf[0]), nodes, ntags > 1 ? buf[2] : 0, phys);
    }
    done += follow;
  }
}

void GmshReader::section_node_data() {
  RawField f;
  f.line = r_.line();
  const long long nstr = r_.integer("number of string tags");
  if (nstr < 0 || nstr > 1000) r_.fail("bad number of string tags");
  for (long long i = 0; i < nstr; ++i) {
    std::string_view s = r_.word();
    if (s.size() >= 2 && s.front() == '"') s = s.substr(1, s.size() - 2);
    if (i == 0) f.name = std::string(s);
  }
  const long long nreal = r_.integer("number of real tags");
  if (nreal < 0 || nreal > 1000) r_.fail("bad number of real tags");
  for (long long i = 0; i < nreal; ++i) r_.real("real tag");
  const long long nint = r_.integer("number of integer tags");
  if (nint < 3 || nint > 1000) r_.fail("$NodeData needs 3 integer tags (step, components, count)");
  long long ints[3];
  for (long long i = 0; i < nint; ++i) {
    const long long v = r_.integer("integer tag");
    if (i < 3) ints[i] = v;
  }
  f.ncomp = static_cast<int>(ints[1]);
  const long long n = ints[2];
  if (f.ncomp < 1 || f.ncomp > 9) r_.fail("$NodeData: bad number of components " + std::to_string(ints[1]));
  if (n < 0) r_.fail("$NodeData: negative count " + std::to_string(n));
  if (binary_) r_.skip_one_newline();
  check_count(static_cast<std::uint64_t>(n), 4 + 8 * f.ncomp, 1 + f.ncomp, "$NodeData");
  f.nodes.resize(n);
  f.values.resize(static_cast<std::size_t>(n) * f.ncomp);
  for (long long i = 0; i < n; ++i) {
    const long long tag = binary_ ? r_.i32() : r_.integer("node tag");
    const Index v = tag < 0 ? kNone : nodes_.find(static_cast<std::uint64_t>(tag));
    if (v == kNone) fail("$NodeData '" + f.name + "': node tag " + std::to_string(tag) + " is not defined in $Nodes");
    f.nodes[i] = v;
    for (int c = 0; c < f.ncomp; ++c) {
      const double x = real_value("node value");
      if (!std::isfinite(x))
        fail("$NodeData '" + f.name + "': value " + std::to_string(c + 1) + " of node " +
             std::to_string(tag) + " is not finite");
      f.values[static_cast<std::size_t>(i) * f.ncomp + c] = x;
    }
  }
  fields_.push_back(std::move(f));
}

void GmshReader::skip_section(const std::string& name) {
  const std::string end = "$End" + name.substr(1);
  // Binary-safe: look for the end marker at the start of a line.
  while (r_.remaining() > 0) {
    r_.skip_line();
    const std::string_view tok = r_.peek_word();
    if (tok == end) {
      r_.word();
      if (name != "$Comments") warn(warnings_, r_.path() + ": section " + name + " skipped");
      return;
    }
  }
  r_.fail("section " + name + " has no " + end);
}

GmshFile GmshReader::read() {
  bool have_format = false;
  while (true) {
    const std::string_view tok = r_.word();
    if (tok.empty()) break;
    const std::string name(tok.substr(0, 64));
    if (name.empty() || name[0] != '$')
      r_.fail("expected a section header ($Name), found '" + name + "'");
    if (!have_format && name != "$MeshFormat")
      r_.fail("expected $MeshFormat first, found '" + name + "' (not a Gmsh file?)");
    if (name == "$MeshFormat") {
      section_format();
      have_format = true;
    } else if (name == "$PhysicalNames") {
      section_physical_names();
    } else if (name == "$Entities" && major_ == 4) {
      section_entities();
    } else if (name == "$Nodes") {
      major_ == 4 ? section_nodes4() : section_nodes2();
    } else if (name == "$Elements") {
      if (node_tags_.empty()) r_.fail("$Elements before $Nodes");
      if (major_ == 4)
        section_elements4();
      else
        binary_ ? section_elements2_binary() : section_elements2_ascii();
    } else if (name == "$NodeData") {
      section_node_data();
    } else {
      skip_section(name);
      continue;
    }
    expect_end(name);
  }
  if (!have_format) throw InputError(r_.path(), 0, "empty file: no $MeshFormat section");
  return assemble();
}

int GmshReader::ref_of(int kind, std::size_t e) const {
  const RawKind& k = kinds_[kind];
  int ref;
  if (major_ == 2) {
    ref = any_physical_ ? k.physical[e] : k.entity[e];
  } else {
    const auto it = entity_physical_.find({kind, k.entity[e]});
    ref = it != entity_physical_.end() ? it->second : any_physical_ ? 0 : k.entity[e];
  }
  // the group write_gmsh gives the elements of ref 0 (every block needs a physical tag for
  // meshio): ref 0 again
  const auto n = names_.find({kind, ref});
  return n != names_.end() && n->second == kUnreferencedGroup ? 0 : ref;
}

void convert_field(const RawField& f, int dim, Index nv, const std::string& path,
                   GmshFile& out, std::vector<std::string>* warnings) {
  VertexField v;
  if (f.ncomp == 1) {
    v.kind = VertexField::kScalar;
  } else if (f.ncomp == 3) {
    v.kind = VertexField::kVector;
  } else if (f.ncomp == 9) {
    v.kind = VertexField::kTensor;
  } else {
    warn(warnings, path + ": $NodeData '" + f.name + "' with " + std::to_string(f.ncomp) +
                       " components skipped (need 1, 3 or 9)");
    return;
  }
  v.ncomp = field_components(v.kind, dim);
  v.values.assign(static_cast<std::size_t>(nv) * v.ncomp, 0.0);
  std::vector<char> seen(nv, 0);
  for (std::size_t i = 0; i < f.nodes.size(); ++i) {
    const double* a = &f.values[i * f.ncomp];
    double* o = &v.values[static_cast<std::size_t>(f.nodes[i]) * v.ncomp];
    seen[f.nodes[i]] = 1;
    if (v.kind == VertexField::kTensor) {
      // Symmetrize the row-major 3x3 and keep the lower triangle row by row.
      int k = 0;
      for (int r = 0; r < dim; ++r)
        for (int c = 0; c <= r; ++c) o[k++] = 0.5 * (a[3 * r + c] + a[3 * c + r]);
    } else {
      for (int c = 0; c < v.ncomp; ++c) o[c] = a[c];
    }
  }
  Index missing = 0;
  for (char s : seen) missing += s ? 0 : 1;
  if (missing > 0)
    throw InputError(path, f.line,
                     "$NodeData '" + f.name + "': " + std::to_string(missing) + " of " +
                         std::to_string(nv) + " nodes have no value");
  out.fields.push_back(std::move(v));
  out.field_names.push_back(f.name);
}

GmshFile GmshReader::assemble() {
  GmshFile out;
  Mesh& m = out.mesh;
  bool flat = kinds_[3].entity.empty();
  for (std::size_t i = 2; flat && i < xyz_.size(); i += 3) flat = xyz_[i] == 0.0;
  m.dim = flat ? 2 : 3;
  const Index nv = static_cast<Index>(node_tags_.size());
  m.xyz.resize(static_cast<std::size_t>(nv) * m.dim);
  for (Index v = 0; v < nv; ++v)
    for (int k = 0; k < m.dim; ++k) m.xyz[static_cast<std::size_t>(v) * m.dim + k] = xyz_[3 * v + k];
  m.vertex_ref.assign(nv, 0);
  m.vertex_tags.assign(nv, 0);
  for (std::size_t e = 0; e < kinds_[0].entity.size(); ++e) {
    const Index v = kinds_[0].nodes[e];
    m.vertex_tags[v] |= kTagCorner;
    m.vertex_ref[v] = ref_of(0, e);
  }
  std::vector<Index>* cells[4] = {nullptr, &m.edges, &m.triangles, &m.tetrahedra};
  std::vector<int>* refs[4] = {nullptr, &m.edge_ref, &m.triangle_ref, &m.tetrahedron_ref};
  std::vector<std::uint8_t>* tags[4] = {nullptr, &m.edge_tags, &m.triangle_tags,
                                        &m.tetrahedron_tags};
  for (int kind = 1; kind < 4; ++kind) {
    *cells[kind] = std::move(kinds_[kind].nodes);
    refs[kind]->resize(kinds_[kind].entity.size());
    for (std::size_t e = 0; e < refs[kind]->size(); ++e) (*refs[kind])[e] = ref_of(kind, e);
    tags[kind]->assign(refs[kind]->size(), 0);
  }
  io_detail::tag_boundary_vertices(m);
  for (const auto& [key, name] : names_)
    if (name != kUnreferencedGroup) m.ref_names[key] = name;
  for (const auto& [type, count] : skipped_)
    warn(warnings_, r_.path() + ": " + std::to_string(count) + " elements of type " +
                        std::to_string(type) + " skipped");
  for (const RawField& f : fields_) convert_field(f, m.dim, nv, r_.path(), out, warnings_);
  return out;
}

}  // namespace

GmshFile read_gmsh(const std::string& path, std::vector<std::string>* warnings) {
  const io_detail::FileData data(path);
  GmshReader reader(path, data, warnings);
  return reader.read();
}

}  // namespace aniso
