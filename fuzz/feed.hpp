#pragma once
// The six readers a libFuzzer target drives (docs/fuzzing.md), each given an input's bytes exactly as the
// command line would read them: the scenario, CONTROLLER.yaml, MODEL.yaml, LE_TEMPLATE.yaml, the campaign, and the run log
// through `stc summary`, `stc export` and `stc measure`. The fuzz targets (fuzz_target.cpp) and the regression
// test of their findings (tests/app/test_fuzz_regressions.cpp) call the same functions, so a finding replays in
// the ordinary build. The contract: a feed returns, or throws stc::InputError for bad input; anything else
// escaping (another exception, a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace stc::fuzz {

using Feed = std::function<void(const std::uint8_t* data, std::size_t size)>;

/// The feeds by target name: scenario, controller, model, le_template, campaign, run_log.
const std::vector<std::string>& feed_names();
/// The feed of a target; std::invalid_argument for an unknown name.
Feed feed_named(const std::string& name);

/// The process's own scratch folder (created on first use, removed at exit): /dev/shm/stc-fuzz-PID, or under the
/// system's temp folder when there is no /dev/shm. The readers that take a path read their input from here.
const std::string& scratch_dir();

/// Runs `read`: a return or an InputError is accepted; any other exception is printed and aborts (a finding,
/// which libFuzzer records with the input).
void expect_clean(const std::string& reader, const std::function<void()>& read);

}  // namespace stc::fuzz
