#include "adapt/summary.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace aniso {

std::string MeshSummary::text(const std::string& title) const {
  std::ostringstream os;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: %lld vertices, %lld elements, %lld edges\n", title.c_str(),
                static_cast<long long>(vertices), static_cast<long long>(elements), static_cast<long long>(edges));
  os << buf;
  std::snprintf(buf, sizeof buf, "  edge length  min %.3f  mean %.3f  max %.3f  in [0.71, 1.41]: %.2f%%\n",
                length_min, length_mean, length_max, 100.0 * in_band);
  os << buf;
  for (int b = 0; b < 9; ++b) {
    if (b + 1 < 9)
      std::snprintf(buf, sizeof buf, "    [%6.4f, %6.4f) %9ld  %6.2f%%\n", kLengthBins[b], kLengthBins[b + 1],
                    length_hist[b], edges ? 100.0 * length_hist[b] / edges : 0.0);
    else
      std::snprintf(buf, sizeof buf, "    [%6.4f,    inf) %9ld  %6.2f%%\n", kLengthBins[b], length_hist[b],
                    edges ? 100.0 * length_hist[b] / edges : 0.0);
    os << buf;
  }
  std::snprintf(buf, sizeof buf, "  quality      worst %.3f  mean %.3f  best %.3f  (%ld inverted)\n",
                quality_min, quality_mean, quality_max, inverted);
  os << buf;
  for (int b = 9; b >= 0; --b) {
    std::snprintf(buf, sizeof buf, "    [%.1f, %.1f%c %9ld  %6.2f%%\n", b / 10.0, (b + 1) / 10.0, b == 9 ? ']' : ')',
                  quality_hist[b], elements ? 100.0 * quality_hist[b] / elements : 0.0);
    os << buf;
  }
  return os.str();
}

namespace {
/// JSON has no inf or NaN: they are written as null.
struct Num {
  double v;
};
std::ostream& operator<<(std::ostream& os, Num n) {
  if (std::isfinite(n.v)) return os << n.v;
  return os << "null";
}
}  // namespace

std::string MeshSummary::json() const {
  std::ostringstream os;
  os.precision(10);
  os << "{\"vertices\":" << vertices << ",\"elements\":" << elements << ",\"edges\":" << edges
     << ",\"length\":{\"min\":" << Num{length_min} << ",\"mean\":" << Num{length_mean} << ",\"max\":" << Num{length_max}
     << ",\"in_band\":" << Num{in_band} << ",\"bins\":[";
  for (int b = 0; b < 9; ++b) os << (b ? "," : "") << kLengthBins[b];
  os << "],\"counts\":[";
  for (int b = 0; b < 9; ++b) os << (b ? "," : "") << length_hist[b];
  os << "]},\"quality\":{\"min\":" << Num{quality_min} << ",\"mean\":" << Num{quality_mean} << ",\"max\":" << Num{quality_max}
     << ",\"inverted\":" << inverted << ",\"counts\":[";
  for (int b = 0; b < 10; ++b) os << (b ? "," : "") << quality_hist[b];
  os << "]}}";
  return os.str();
}

}  // namespace aniso
