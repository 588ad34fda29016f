// The readers' feeds (fuzz/feed.hpp): each input's bytes handed to the reader the command line uses, named as
// a file of the repository where the reader resolves relative references (a scenario's controller.file, a
// campaign's base), or written to the scratch folder where the reader takes a path.
#include "fuzz/feed.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <typeinfo>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "runner/campaign.hpp"
#include "scenarios/controller_file.hpp"
#include "scenarios/le_template_file.hpp"
#include "scenarios/model_file.hpp"
#include "scenarios/scenario.hpp"

namespace stc::fuzz {
namespace {

std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Removes the scratch folder when the process ends normally (libFuzzer's -runs=N, -max_total_time=S).
struct ScratchOwner {
  std::string path;
  ScratchOwner() {
    std::error_code ec;
    const std::filesystem::path shm = "/dev/shm";
    const auto root = std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path();
    path = (root / ("stc-fuzz-" + std::to_string(getpid()))).string();
    std::filesystem::create_directories(path);
  }
  ~ScratchOwner() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

/// Writes the bytes to scratch_dir()/name (overwriting) and returns that path.
std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (std::filesystem::path(scratch_dir()) / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) throw std::runtime_error("fuzz: cannot write the input to '" + path + "'");
  return path;
}

/// The commands' output goes nowhere (std::cout and what C stdio writes to fd 1 alike); their one-line error is
/// kept for the report of a finding.
struct Quiet {
  std::ostringstream out, err;
  std::streambuf* cout_was = std::cout.rdbuf(out.rdbuf());
  std::streambuf* cerr_was = std::cerr.rdbuf(err.rdbuf());
  int stdout_was = -1;
  Quiet() {
    std::fflush(stdout);
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) {
      stdout_was = dup(STDOUT_FILENO);
      dup2(null_fd, STDOUT_FILENO);
      close(null_fd);
    }
  }
  ~Quiet() {
    std::fflush(stdout);
    if (stdout_was >= 0) {
      dup2(stdout_was, STDOUT_FILENO);
      close(stdout_was);
    }
    std::cout.rdbuf(cout_was);
    std::cerr.rdbuf(cerr_was);
  }
  Quiet(const Quiet&) = delete;
  Quiet& operator=(const Quiet&) = delete;
};

/// `stc ARGS…` in-process. Exit 0 is a success; exit 2 (refused with its one-line error) returns that line;
/// exit 1 means an exception other than an InputError reached the command line: a finding, thrown on.
std::string run_command(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  int rc = 0;
  std::string err;
  {
    const Quiet q;
    rc = app::run_stc(static_cast<int>(argv.size()), argv.data());
    err = q.err.str();
  }
  if (rc == 0) return "";
  if (rc == 2) return err;
  std::string line = "`";
  for (const std::string& a : args) line += a + (&a == &args.back() ? "` " : " ");
  throw std::runtime_error(line + "exited " + std::to_string(rc) + ", not 0 or 2: " + err);
}

void feed_scenario(const std::uint8_t* data, std::size_t size) {
  static const std::string file = STC_SOURCE_DIR "/scenarios/library/fuzz-input.yaml";
  (void)scenario::parse_scenario(text_of(data, size), file);
}

void feed_controller(const std::uint8_t* data, std::size_t size) {
  // The reader also builds the stack, which checks the models and the gains designed from them.
  (void)scenario::read_controller_file(write_input("CONTROLLER.yaml", data, size));
}

void feed_model(const std::uint8_t* data, std::size_t size) {
  (void)scenario::hammerstein(scenario::read_model_file(write_input("MODEL.yaml", data, size)));
}

void feed_le_template(const std::uint8_t* data, std::size_t size) {
  // The reader also builds the template (its grids, blends and static maps), as `measurement.template` does.
  (void)scenario::read_le_template(write_input("LE_TEMPLATE.yaml", data, size));
}

void feed_campaign(const std::uint8_t* data, std::size_t size) {
  // Parsing validates every run's scenario with its overrides applied, as `stc sweep` and `stc regress` do first.
  static const std::string file = STC_SOURCE_DIR "/scenarios/campaigns/fuzz-input.yaml";
  (void)runner::parse_campaign(text_of(data, size), file);
}

void feed_run_log(const std::uint8_t* data, std::size_t size) {
  // All three commands read every input; the refusals (exit 2) are one InputError after them. measure's first
  // frame is given (30 ms): the seed's 100 ms run (fuzz/corpus/run_log/) ends before the default one.
  const std::string log = write_input("run.h5", data, size);
  const std::string refused = run_command({"stc", "summary", log, "--json"}) +
                              run_command({"stc", "export", log, "--csv", scratch_dir() + "/export"}) +
                              run_command({"stc", "measure", log, "--method", "all", "--from-s", "0.03"});
  if (!refused.empty()) throw InputError("log", refused);
}

const std::map<std::string, Feed>& feeds() {
  static const std::map<std::string, Feed> f = {{"scenario", feed_scenario},
                                                {"controller", feed_controller},
                                                {"model", feed_model},
                                                {"le_template", feed_le_template},
                                                {"campaign", feed_campaign},
                                                {"run_log", feed_run_log}};
  return f;
}

}  // namespace

const std::vector<std::string>& feed_names() {
  static const std::vector<std::string> names = {"scenario", "controller", "model", "le_template", "campaign",
                                                 "run_log"};
  return names;
}

Feed feed_named(const std::string& name) {
  const auto it = feeds().find(name);
  if (it == feeds().end()) throw std::invalid_argument("fuzz: no reader '" + name + "'");
  return it->second;
}

const std::string& scratch_dir() {
  static const ScratchOwner owner;
  return owner.path;
}

void expect_clean(const std::string& reader, const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError&) {
    // The contract: bad input is refused with a located message (exit 2 on the command line).
  } catch (const std::exception& e) {
    std::cerr << "fuzz: " << reader << ": a " << typeid(e).name() << " escaped, not an InputError: " << e.what() << "\n";
    std::abort();
  } catch (...) {
    std::cerr << "fuzz: " << reader << ": a non-std exception escaped\n";
    std::abort();
  }
}

}  // namespace stc::fuzz
