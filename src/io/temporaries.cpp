#include "io/temporaries.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>
#include <vector>

namespace aniso {

namespace {

// What the signal handler reads: fixed storage and flags only (unlink and raise are
// async-signal-safe; std::string and std::vector are not).
constexpr int kSlots = 256;
constexpr int kMaxPath = 4096;
char g_paths[kSlots][kMaxPath];
volatile std::sig_atomic_t g_used[kSlots];

struct Entry {
  std::string temp, final_path;
  bool used = false;
};
std::vector<Entry>& entries() {
  static std::vector<Entry> e(kSlots);
  return e;
}

extern "C" void remove_temporaries(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i]) unlink(g_paths[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

int register_temporary(const std::string& temp, const std::string& final_path) {
  auto& e = entries();
  for (int i = 0; i < kSlots; ++i) {
    if (e[i].used) continue;
    e[i] = {temp, final_path, true};
    if (temp.size() < kMaxPath) {
      std::memcpy(g_paths[i], temp.c_str(), temp.size() + 1);
      g_used[i] = 1;
    }
    return i;
  }
  return -1;  // more outputs at once than slots: not removed on a signal, still removed on errors
}

void unregister_temporary(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  g_used[slot] = 0;
  entries()[slot] = Entry{};
}

std::string user_path(const std::string& path) {
  for (const Entry& e : entries())
    if (e.used && e.temp == path) return e.final_path;
  return path;
}

bool is_registered_temporary(const std::string& path) {
  for (const Entry& e : entries())
    if (e.used && e.temp == path) return true;
  return false;
}

void install_temporary_cleanup() {
  std::signal(SIGINT, remove_temporaries);
  std::signal(SIGTERM, remove_temporaries);
}

}  // namespace aniso
