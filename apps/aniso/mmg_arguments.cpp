// MMG's single-dash options, each taken or refused by name (see the table in README.md).
#include <cctype>
#include <cstring>
#include <string>
#include <vector>

#include "cli.hpp"
#include "core/error.hpp"

namespace aniso::cli {

namespace {

enum class Take {
  kRename,  ///< becomes the Aniso option `aniso` (with its value, if it takes one)
  kSame,    ///< what Aniso always does: dropped, with its value
  kRefuse,  ///< not supported: exit 2 naming it, with `why`
};

struct MmgOption {
  const char* name;
  Take take;
  const char* aniso;  ///< kRename: the Aniso spelling; kSame, kRefuse: why
  int values;         ///< 0: a flag; 1: one value; -1: an optional numeric value
};

/// Every option of mmg2d, mmg3d and mmgs 5.x (their -h), in the order of that help.
constexpr MmgOption kOptions[] = {
    {"-in", Take::kSame, "the input is Aniso's positional argument", 0},
    {"-out", Take::kRename, "-o", 1},
    {"-sol", Take::kRename, "--metric", 1},
    {"-met", Take::kRename, "--metric", 1},
    {"-hmin", Take::kRename, "--hmin", 1},
    {"-hmax", Take::kRename, "--hmax", 1},
    {"-hsiz", Take::kRename, "--hsiz", 1},
    {"-hausd", Take::kRename, "--hausd", 1},
    {"-hgrad", Take::kRename, "--hgrad", 1},
    {"-ar", Take::kRename, "--angle", 1},
    {"-nr", Take::kRename, "--no-angle", 0},
    {"-optim", Take::kRename, "--optim", 0},
    {"-noinsert", Take::kRename, "--noinsert", 0},
    {"-noswap", Take::kRename, "--noswap", 0},
    {"-nomove", Take::kRename, "--nomove", 0},
    {"-nosurf", Take::kRename, "--nosurf", 0},
    {"-d", Take::kRename, "--check", 0},  // MMG's debug mode: its checks after each step
    {"-val", Take::kRename, "--defaults", 0},
    {"-A", Take::kSame, "Aniso's metrics are always anisotropic tensors", 0},
    {"-nofem", Take::kSame, "Aniso never forces a finite-element mesh (cells with every vertex on the boundary are kept)", 0},
    {"-opnbdy", Take::kSame, "Aniso always keeps the listed interior facets", 0},
    {"-octree", Take::kSame, "a tuning parameter of MMG's Delaunay insertion, which Aniso does not use", 1},
    {"-m", Take::kRename, "--max-memory", 1},
    {"-rn", Take::kRefuse, "Aniso always renumbers its output (a Hilbert curve in 3D) and has no SCOTCH", -1},
    {"-default", Take::kRefuse, "Aniso reads no parameter files (DEFAULT.mmg*): give the options on the command line", 0},
    {"-f", Take::kRefuse, "Aniso reads no parameter files: give the options on the command line", 1},
    {"-ls", Take::kRefuse, "level-set discretisation is not in Aniso yet (aniso metric --interface builds a metric for one)", -1},
    {"-lssurf", Take::kRefuse, "level-set discretisation is not in Aniso yet", -1},
    {"-isoref", Take::kRefuse, "level-set discretisation is not in Aniso yet", 1},
    {"-rmc", Take::kRefuse, "level-set discretisation is not in Aniso yet", -1},
    {"-lag", Take::kRefuse, "Lagrangian motion is not in Aniso yet", -1},
    {"-nsd", Take::kRefuse, "Aniso keeps every subdomain", 1},
    {"-hgradreq", Take::kRefuse, "Aniso grades from every vertex alike (-hgrad)", 1},
    {"-nosizreq", Take::kRefuse, "Aniso keeps no sizes of required entities apart from the metric", 0},
    {"-nreg", Take::kRefuse, "Aniso does not regularise normals: a surface without --surface is its input made smooth (PN patches)", 0},
    {"-xreg", Take::kRefuse, "Aniso does not regularise vertices: they stay on the input's reconstruction", 0},
    {"-optimLES", Take::kRefuse, "Aniso has no LES-specific optimisation (-optim keeps the input's sizes)", 0},
    {"-3dMedit", Take::kRefuse, "Aniso writes planar meshes in dimension 2 (Medit reads them)", 1},
    {"-msh", Take::kRefuse, "Aniso picks the format from the file extension: name the output x.msh", 1},
    {"-keep-ref", Take::kRefuse, "Aniso always keeps the references", 0},
};

const MmgOption* find_option(const std::string& a) {
  for (const MmgOption& o : kOptions)
    if (a == o.name) return &o;
  return nullptr;
}

bool is_number(const std::string& s) {
  if (s.empty()) return false;
  const size_t k = s[0] == '-' || s[0] == '+' ? 1 : 0;
  return k < s.size() && (std::isdigit(static_cast<unsigned char>(s[k])) || s[k] == '.');
}

/// -word (letters, digits, '-', '_'): an option name, not a value such as "-x^2" or "-1".
bool looks_like_option(const std::string& a) {
  if (a.size() <= 2 || a[0] != '-' || !std::isalpha(static_cast<unsigned char>(a[1]))) return false;
  for (char c : a)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') return false;
  return true;
}

}  // namespace

std::vector<std::string> translate_mmg_arguments(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  out.reserve(args.size());
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const MmgOption* o = find_option(a);
    if (o == nullptr) {
      if (a == "-v" && i + 1 < args.size() && is_number(args[i + 1])) {
        out.push_back("--verbose=" + args[++i]);  // "-v -1": quiet, as in MMG
        continue;
      }
      // A single-dash word that is no MMG option would reach the parser as bundled one-letter
      // flags (-hsiz as -h -s -i -z: the help, exit 0; -optim as -o ptim): refused by name.
      if (looks_like_option(a))
        throw InputError(a, 0, "unknown option (Aniso's own options start with --; MMG's are listed in README.md)");
      out.push_back(a);
      continue;
    }
    if (o->take == Take::kRefuse) throw InputError(a, 0, std::string("not supported (") + o->aniso + ")");
    // the option's value: always for 1, when numeric for -1 (MMG's "-ls" alone means -ls 0)
    const bool has_value = i + 1 < args.size() && (o->values == 1 || (o->values == -1 && is_number(args[i + 1])));
    if (o->values == 1 && !has_value) throw InputError(a, 0, "needs a value");
    if (o->take == Take::kSame) {
      if (has_value) ++i;
      continue;
    }
    out.push_back(o->aniso);
    if (!has_value) continue;
    const std::string& value = args[++i];
    // "=" keeps a negative value ("-hgrad -1") from being read as an option
    if (value[0] == '-') out.back() += "=" + value;
    else out.push_back(value);
  }
  return out;
}

}  // namespace aniso::cli
