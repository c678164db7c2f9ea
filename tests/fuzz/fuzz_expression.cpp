// Fuzzes the expression compiler: parse, then evaluate with derivatives in 2D and 3D.
#include <string>

#include "core/error.hpp"
#include "expr/expr.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const aniso::Expression e = aniso::Expression::parse(text, {"t"});
    const double p[3] = {0.25, -0.5, 0.75};
    (void)e.eval(p, 2);
    (void)e.eval(p, 3);
    (void)e.value(p);
  } catch (const aniso::InputError&) {
  }
  return 0;
}
