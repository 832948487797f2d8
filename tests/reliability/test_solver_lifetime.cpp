// A solver outlives neither its coupler nor its socket file (docs/reliability.md, "Solver lifetime"):
//  - `dem serve` and `fluid serve` exit when the coupler that started them is gone, also while that coupler is an
//    unreaped zombie (kill(pid, 0) still succeeds on it; the reparenting of the solver is what tells);
//  - a solver that stops removes the ipc socket file it bound (libzmq 4.3 leaves it);
//  - `coupler run` leaves nothing in the temporary folder: its solvers' sockets are in a private folder, removed
//    by the coupler or, when the coupler is killed by SIGKILL, by the last of its solvers to stop.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/prctl.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "program_runner.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using cosim::reliability_testing::fresh_dir;
using cosim::reliability_testing::kBin;
using cosim::reliability_testing::kSource;
using cosim::reliability_testing::read_text;
using cosim::reliability_testing::run_program;
using namespace std::chrono_literals;

/// Only catches a hang: the solver looks for its coupler every 0.2 s.
constexpr auto kDeadline = 30s;

/// Exit status of child `pid` once it has ended within kDeadline, or -1 (then it is killed).
int wait_with_deadline(pid_t pid) {
  const auto until = std::chrono::steady_clock::now() + kDeadline;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(50ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

// A stand-in coupler (a forked child) starts `program serve ipc://DIR/socket --parent-pid <itself>`, as `coupler run`
// does, and exits at once. This test process is a child subreaper, so the solver is reparented to it, and it leaves
// the stand-in unreaped: a zombie, on which kill(pid, 0) succeeds. The solver must still see that its coupler is gone.
TEST(SolverLifetime, ServeExitsWhenItsCouplerIsGoneEvenAsAnUnreapedZombieAndRemovesItsSocket) {
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  for (const std::string program : {"dem", "fluid"}) {
    const fs::path dir = fresh_dir("lifetime_" + program);
    const fs::path socket = dir / "socket";
    int pid_pipe[2];
    ASSERT_EQ(::pipe(pid_pipe), 0);
    const pid_t coupler = ::fork();
    if (coupler == 0) {
      const std::string executable = (kBin / program).string(), endpoint = "ipc://" + socket.string();
      const std::string parent = std::to_string(::getpid()), err = (dir / "stderr.txt").string();
      std::vector<std::string> strings = {executable, "serve", endpoint, "--parent-pid", parent, "--idle-timeout", "120"};
      std::vector<char*> argv;
      for (std::string& s : strings) argv.push_back(s.data());
      argv.push_back(nullptr);
      posix_spawn_file_actions_t actions;
      posix_spawn_file_actions_init(&actions);
      posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      pid_t solver = 0;
      if (::posix_spawn(&solver, executable.c_str(), &actions, nullptr, argv.data(), environ) != 0) ::_exit(2);
      // Once the socket exists the solver is serving: exit then, without a Shutdown.
      for (int i = 0; i < 600 && !fs::exists(socket); ++i) std::this_thread::sleep_for(50ms);
      (void)!::write(pid_pipe[1], &solver, sizeof solver);
      ::_exit(0);
    }
    ::close(pid_pipe[1]);
    pid_t solver = 0;
    ASSERT_EQ(::read(pid_pipe[0], &solver, sizeof solver), static_cast<ssize_t>(sizeof solver));
    ::close(pid_pipe[0]);
    ASSERT_TRUE(fs::exists(socket)) << program << ": never bound " << socket;
    std::this_thread::sleep_for(300ms);  // the stand-in has exited by now; kill(pid, 0) still finds its zombie
    ASSERT_EQ(::kill(coupler, 0), 0) << "the stand-in coupler should be an unreaped zombie";

    EXPECT_EQ(wait_with_deadline(solver), 1) << program << " serve did not exit when its coupler was gone";
    const std::string err = read_text(dir / "stderr.txt");
    EXPECT_NE(err.find("the coupler (pid " + std::to_string(coupler) + ") is gone"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(fs::symlink_status(socket))) << program << " serve left its socket file " << socket;
    int status = 0;
    ::waitpid(coupler, &status, 0);
  }
}

/// A fresh folder with the default scenario s.yaml, its packing, and an empty tmp/ for the run's TMPDIR.
fs::path coupler_run_folder(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  fs::create_directories(dir / "prepared");
  fs::create_directories(dir / "tmp");
  fs::copy_file(kSource / "scenarios/default.yaml", dir / "s.yaml");
  fs::copy_file(kSource / "scenarios/prepared/small.h5", dir / "prepared/small.h5");
  return dir;
}

// A coupled run, successful or ended by a solver's failure, leaves no socket file or folder in the temporary folder.
TEST(SolverLifetime, CouplerRunLeavesNothingInTheTemporaryFolder) {
  const fs::path dir = coupler_run_folder("lifetime_coupler"), tmp = dir / "tmp";
  const char* before = std::getenv("TMPDIR");
  const std::string saved = before ? before : "";
  ::setenv("TMPDIR", tmp.c_str(), 1);  // the coupler's and its solvers' temporary folder
  const auto ok = run_program("coupler", {"run", "s.yaml", "--out", "ok.h5", "--set", "time.end=0.001"}, dir);
  // dt = 2 ms blows the DEM up in its second step (test_blow_up.cpp): the coupler ends the run with the DEM's error.
  const auto failed =
      run_program("coupler", {"run", "s.yaml", "--out", "failed.h5", "--set", "time.dt=2e-3"}, dir);
  if (before) {
    ::setenv("TMPDIR", saved.c_str(), 1);
  } else {
    ::unsetenv("TMPDIR");
  }
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(failed.exit_code, 1) << failed.err;
  EXPECT_NE(failed.err.find("blow-up at step"), std::string::npos) << failed.err;
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(tmp)) left.push_back(entry.path().filename().string());
  EXPECT_TRUE(left.empty()) << left.size() << " left in " << tmp << ", e.g. " << (left.empty() ? "" : left.front());
}

/// Starts `coupler args...` in `dir` with TMPDIR = `tmp` (the folder of its sockets), stderr to dir/stderr.txt.
pid_t spawn_coupler(const std::vector<std::string>& args, const fs::path& dir, const fs::path& tmp) {
  const pid_t child = ::fork();
  if (child == 0) {
    std::vector<std::string> strings = {(kBin / "coupler").string()};
    strings.insert(strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : strings) argv.push_back(s.data());
    argv.push_back(nullptr);
    const int log = ::open((dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (::chdir(dir.c_str()) != 0 || log < 0 || ::setenv("TMPDIR", tmp.c_str(), 1) != 0) ::_exit(126);
    ::dup2(log, STDERR_FILENO);
    ::execv(strings.front().c_str(), argv.data());
    ::_exit(127);
  }
  return child;
}

std::vector<std::string> entries_of(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  return names;
}

// A coupler killed by SIGKILL cannot remove its private socket folder: its two solvers (the DEM and the drag-law
// fluid), which exit when it is gone, remove their sockets and the last of them the folder. Before: the empty folder
// cosim-PID-XXXXXX was left.
TEST(SolverLifetime, ACouplerKilledBySigkillLeavesNoSocketFolderOnceItsSolversHaveStopped) {
  const fs::path dir = coupler_run_folder("lifetime_sigkill"), tmp = dir / "tmp";
  // 100 s of simulated time: still running when it is killed (one frame every 10 s).
  const pid_t coupler = spawn_coupler(
      {"run", "s.yaml", "--out", "run.h5", "--set", "time.end=100", "--set", "output.interval=10", "--set",
       "fluid={density: 1000, viscosity: 1.0e-3, mesh_size: 0.01, core_ratio: 0.72}", "--set",
       "coupling={fluid_solver: drag-law, drag_coefficient: 2.0}"},
      dir, tmp);
  ASSERT_GT(coupler, 0);
  const std::string prefix = "cosim-" + std::to_string(coupler) + "-";  // the folder's name, less mkdtemp's suffix
  const auto bound = [&] {
    for (const auto& entry : fs::directory_iterator(tmp))
      if (fs::exists(entry.path() / "dem") && fs::exists(entry.path() / "fluid")) return true;
    return false;
  };
  const auto until = std::chrono::steady_clock::now() + kDeadline;
  while (!bound() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(20ms);
  const bool both_bound = bound();
  const std::vector<std::string> running = entries_of(tmp);
  ::kill(coupler, SIGKILL);
  int status = 0;
  ::waitpid(coupler, &status, 0);
  ASSERT_TRUE(both_bound) << "the solvers never bound their sockets in " << tmp << "\n" << read_text(dir / "stderr.txt");
  ASSERT_EQ(running.size(), 1u) << "one private folder while running";
  EXPECT_EQ(running.front().rfind(prefix, 0), 0u) << running.front() << " is not named " << prefix << "XXXXXX";
  // The solvers look for their coupler every 0.2 s: the folder goes soon; kDeadline only catches a hang.
  const auto gone_by = std::chrono::steady_clock::now() + kDeadline;
  while (!entries_of(tmp).empty() && std::chrono::steady_clock::now() < gone_by) std::this_thread::sleep_for(50ms);
  const std::vector<std::string> left = entries_of(tmp);
  EXPECT_TRUE(left.empty()) << left.size() << " left in " << tmp << ", e.g. " << (left.empty() ? "" : left.front());
  while (::waitpid(-1, &status, WNOHANG) > 0) {
  }  // solvers reparented to this process (a subreaper after the first test)
}

}  // namespace
