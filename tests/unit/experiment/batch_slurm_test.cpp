// The Slurm recipe (tools/batch-slurm.sh: a job array of shards, then a dependent merge job) on
// a real single-node Slurm cluster that the test starts itself: slurmctld and slurmd from
// Debian's packages, run in the foreground with a configuration, state and spool of their own in
// a temporary directory, on two free loopback ports, with no authentication (auth/none) and no
// cgroups. tools/install-deps.sh installs Slurm, so its absence is a failure, not a skip. Starting
// the cluster takes well under a second; the batch about ten seconds, most of it Slurm's
// scheduling.
#include <fcntl.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/paths.h"
#include "support/read_file.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;
using hycar::test::read_file;
using hycar::test::shell_quote;

namespace {

using hycar::test::kHycarExecutable;
using hycar::test::kSourceDir;

// A loopback port that nothing listens on now.
int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  REQUIRE(s >= 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  REQUIRE(::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  socklen_t len = sizeof a;
  REQUIRE(::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0);
  ::close(s);
  return ntohs(a.sin_port);
}

// The first of `names` that exists, else empty.
std::string find_program(std::initializer_list<const char*> names) {
  for (const char* n : names) {
    if (fs::exists(n))
      return n;
  }
  return {};
}

// Daemons this test started, stopped when it ends however it ends: SIGTERM, which both take
// for a clean shutdown, and SIGKILL for what is still there after 10 s.
class Daemons {
 public:
  Daemons() = default;
  Daemons(const Daemons&) = delete;
  Daemons& operator=(const Daemons&) = delete;
  void add(pid_t pid) { pids_.push_back(pid); }
  ~Daemons() {
    for (pid_t pid : pids_)
      ::kill(pid, SIGTERM);
    for (pid_t pid : pids_) {
      int status = 0;
      bool gone = false;
      for (int i = 0; i < 100 && !gone; ++i) {
        gone = ::waitpid(pid, &status, WNOHANG) == pid;
        if (!gone)
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
      if (!gone) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
      }
    }
  }

 private:
  std::vector<pid_t> pids_;
};

// One controller and one compute node, "node1", with this machine's cores.
class SlurmCluster {
 public:
  SlurmCluster() {
    const std::string ctld = find_program({"/usr/sbin/slurmctld", "/usr/bin/slurmctld"});
    const std::string slurmd = find_program({"/usr/sbin/slurmd", "/usr/bin/slurmd"});
    INFO("Slurm is missing: tools/install-deps.sh installs slurmctld, slurmd and slurm-client");
    REQUIRE(!ctld.empty());
    REQUIRE(!slurmd.empty());
    REQUIRE(hycar::test::run_shell("command -v sbatch", dir_.file("which.log")).exit_code == 0);
    for (const char* d : {"state", "spool", "log"})
      fs::create_directories(dir_.file(d));
    const passwd* user = ::getpwuid(::geteuid());
    REQUIRE(user != nullptr);
    const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
    const std::string d = dir_.path().string();
    conf_ = dir_.file("slurm.conf");
    const int ctld_port = free_port();
    int slurmd_port = free_port();
    while (slurmd_port == ctld_port)
      slurmd_port = free_port();
    std::ofstream(conf_)
        << "ClusterName=hycartest\n"
        << "SlurmctldHost=localhost(127.0.0.1)\n"
        << "SlurmctldPort=" << ctld_port << "\n"
        << "SlurmdPort=" << slurmd_port << "\n"
        << "SlurmUser=" << user->pw_name << "\n"
        << "AuthType=auth/none\nCredType=cred/none\n"
        << "StateSaveLocation=" << d << "/state\n"
        << "SlurmdSpoolDir=" << d << "/spool\n"
        << "SlurmctldPidFile=" << d << "/slurmctld.pid\n"
        << "SlurmdPidFile=" << d << "/slurmd.pid\n"
        << "SlurmctldLogFile=" << d << "/log/slurmctld.log\n"
        << "SlurmdLogFile=" << d << "/log/slurmd.log\n"
        << "ProctrackType=proctrack/pgid\nTaskPlugin=task/none\n"
        << "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
        << "MpiDefault=none\nReturnToService=2\nSwitchType=switch/none\n"
        << "JobCompType=jobcomp/none\n"
        << "AccountingStorageType=accounting_storage/none\n"
        << "JobAcctGatherType=jobacct_gather/none\n"
        << "NodeName=node1 NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=" << cpus
        << " State=UNKNOWN\n"
        << "PartitionName=debug Nodes=node1 Default=YES MaxTime=INFINITE State=UP\n";
    daemons_.add(spawn({ctld, "-D", "-i", "-f", conf_.string()}, dir_.file("log/slurmctld.out")));
    daemons_.add(
        spawn({slurmd, "-D", "-f", conf_.string(), "-N", "node1"}, dir_.file("log/slurmd.out")));
    const auto start = std::chrono::steady_clock::now();
    std::string state;
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(30)) {
      state = run("sinfo -h -o %T").output;
      if (state.rfind("idle", 0) == 0)
        break;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    startup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    INFO("node state: " << state << "\n" << logs());
    REQUIRE(state.rfind("idle", 0) == 0);
  }

  SlurmCluster(const SlurmCluster&) = delete;
  SlurmCluster& operator=(const SlurmCluster&) = delete;

  // `command` run with this cluster's configuration.
  hycar::test::ShellResult run(const std::string& command) const {
    return hycar::test::run_shell("SLURM_CONF=" + shell_quote(conf_.string()) + " " + command,
                                  dir_.file("command.log"));
  }
  std::string env() const { return "SLURM_CONF=" + shell_quote(conf_.string()); }
  double startup_s() const { return startup_s_; }
  std::string logs() const {
    std::string all;
    for (const char* f :
         {"log/slurmctld.log", "log/slurmd.log", "log/slurmctld.out", "log/slurmd.out"})
      all += std::string("== ") + f + "\n" + read_file(dir_.file(f));
    return all;
  }

 private:
  // `argv` started with its output in `log`; it gets SIGTERM if this process dies first, so that
  // a test killed midway leaves no daemon behind.
  static pid_t spawn(const std::vector<std::string>& argv, const fs::path& log) {
    std::vector<char*> args;
    for (const auto& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent)
        ::_exit(127);
      const int in = ::open("/dev/null", O_RDONLY);
      const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in < 0 || out < 0)
        ::_exit(127);
      ::dup2(in, 0);
      ::dup2(out, 1);
      ::dup2(out, 2);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    return pid;
  }

  hycar::test::TempDir dir_;  // declared first: removed after the daemons have stopped
  Daemons daemons_;
  fs::path conf_;
  double startup_s_ = 0;
};

}  // namespace

TEST_CASE("Slurm recipe: a job array of shards and a dependent merge give one batch's summary",
          "[shard][slurm]") {
  SlurmCluster cluster;
  hycar::test::TempDir dir;
  const std::string cd = "cd " + shell_quote(dir.path().string()) + " && ";
  const fs::path scenario = dir.file("small.ini");
  // The Table 1 local run cut down, as in the [shard] tests: about 0.4 s a run.
  std::ofstream(scenario) << "@include " << (kSourceDir / "config/localization/local.ini").string()
                          << "\n[run]\ncycles = 20\n[grid]\nresolution = 0.04\n[localizer]\n"
                             "particles = 100\ntable_headings = 8\n";
  const std::string hycar = shell_quote(kHycarExecutable.string());
  const auto one = hycar::test::run_shell(
      cd + hycar + " batch " + shell_quote(scenario.string()) + " --runs 4 --jobs 2 -o one",
      dir.file("one.log"));
  INFO(one.output);
  REQUIRE(one.exit_code == 0);

  const auto start = std::chrono::steady_clock::now();
  // --wait: the script returns when the merge job has ended, with its exit status; `timeout`
  // keeps a stuck cluster from holding the test.
  const auto sharded = hycar::test::run_shell(
      cd + cluster.env() + " HYCAR=" + hycar + " timeout 120 " +
          shell_quote((kSourceDir / "tools/batch-slurm.sh").string()) + " " +
          shell_quote(scenario.string()) + " --runs 4 --shards 2 -o two --wait -- --output=" +
          shell_quote(dir.file("slurm-%x-%A_%a.out").string()),
      dir.file("slurm.log"));
  const double batch_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string job_logs;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    if (e.path().filename().string().rfind("slurm-", 0) == 0)
      job_logs += "== " + e.path().filename().string() + "\n" + read_file(e.path());
  }
  INFO(sharded.output << job_logs << cluster.logs() << "cluster up in " << cluster.startup_s()
                      << " s, array and merge done in " << batch_s << " s");
  REQUIRE(sharded.exit_code == 0);
  CHECK_THAT(job_logs, Catch::Matchers::Contains("shard 1/2: 2 runs done") &&
                           Catch::Matchers::Contains("shard 2/2: 2 runs done") &&
                           Catch::Matchers::Contains("4 of 4 runs"));
  for (const char* f : {"summary.json", "summary.csv", "REPORT.md", "localization.png"}) {
    INFO(f);
    const std::string expected = read_file(dir.file("one") / f);
    REQUIRE(!expected.empty());
    CHECK(read_file(dir.file("two") / f) == expected);
  }
}
