// Fuzzes the problem files of `aniso solve` (JSON: mesh specs, expressions, boundary conditions).
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "fuzz_common.hpp"
#include "pipeline/problem_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Resource bound of the harness, not of the reader: the mesh specs may legitimately ask for
  // 32 million triangles ({"square": 4000}), which is no finding, only a slow input.
  const auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_object() && j.contains("mesh") && j["mesh"].is_object())
    for (const auto& [key, value] : j["mesh"].items()) {
      if (value.is_number() && value.get<double>() > 64) return 0;
      if (value.is_array())
        for (const auto& v : value)
          if (key == "n" && v.is_number() && v.get<double>() > 64) return 0;
    }
  const std::string path = aniso_fuzz::as_file(data, size, ".json");
  try {
    (void)aniso::read_problem_file(path);
  } catch (const aniso::InputError&) {
  }
  return 0;
}
