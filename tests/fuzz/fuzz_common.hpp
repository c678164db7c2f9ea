#pragma once
// Shared by the libFuzzer harnesses (tests/fuzz, `make fuzz`): the input bytes as a file with
// the extension the reader dispatches on, since the readers take paths (they report file and
// line). Each harness accepts InputError, the readers' one documented failure; anything else —
// another exception, a crash, a leak, a sanitizer report, a hang — is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace aniso_fuzz {

/// Writes data to a per-process file ending in `extension` and returns its path. In /dev/shm
/// (memory) when there is one: in /tmp on this machine's disk a quarter of each harness's time
/// went to waiting for the writes (700 s of wall time gave 390-520 s of CPU).
inline std::string as_file(const uint8_t* data, size_t size, const std::string& extension) {
  static const std::string stem =
      std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") + "/aniso-fuzz-" + std::to_string(getpid());
  const std::string path = stem + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return path;
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace aniso_fuzz
