#pragma once
// Helpers of the end-to-end tests, which run teleomap and the examples as separate processes.
#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace teleomap::test {

/// Start args[0] (a path) with the arguments; stdout goes to `stdout_to` when given. -1 on failure.
pid_t spawnProcess(const std::vector<std::string>& args, const std::filesystem::path& stdout_to = {});
/// Wait for the process; its exit code, -1 when it did not exit normally.
int waitProcess(pid_t pid);
/// A UDP port on 127.0.0.1 that was free a moment ago.
std::uint16_t freeUdpPort();
/// The cells of a CSV file, without empty lines and '#' comments.
std::vector<std::vector<std::string>> readCsvCells(const std::filesystem::path& path);

}  // namespace teleomap::test
