#pragma once
/// The temporary files of this process's outputs (written whole, then renamed into place):
/// registered while they exist so that an interrupted run removes them (SIGINT, SIGTERM) and so
/// that errors name the file the user asked for, not the temporary.
#include <string>

namespace aniso {

/// Records `temp` as the temporary of `final_path`; returns its slot for unregister_temporary.
int register_temporary(const std::string& temp, const std::string& final_path);
/// The temporary of `slot` is gone (renamed into place or removed).
void unregister_temporary(int slot);
/// The user's name for `path`: its final path when `path` is a registered temporary, else itself.
std::string user_path(const std::string& path);
/// True when `path` is a registered temporary (a writer may then write it directly).
bool is_registered_temporary(const std::string& path);
/// SIGINT and SIGTERM remove every registered temporary, then end the process as the signal
/// would have (exit status 128 + signal).
void install_temporary_cleanup();

}  // namespace aniso
