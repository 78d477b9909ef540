#include "support/processes.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fstream>
#include <sstream>

#include "teleomap/runtime/udp.hpp"

extern char** environ;

namespace teleomap::test {

pid_t spawnProcess(const std::vector<std::string>& args, const std::filesystem::path& stdout_to) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (!stdout_to.empty()) posix_spawn_file_actions_addopen(&fa, 1, stdout_to.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

int waitProcess(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::uint16_t freeUdpPort() {
  runtime::UdpSocket s;
  s.bind({"127.0.0.1", 0});
  return s.boundPort();
}

std::vector<std::vector<std::string>> readCsvCells(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (line.back() == ',') cells.emplace_back();  // getline drops a last, empty cell
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace teleomap::test
