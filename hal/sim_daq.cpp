// The sim backend (hal/sim_daq.hpp): the quasi-1D or the reduced plant stepped once per Reading with the set-boundary
// hold and dip, in the loop's thread or, with run_ahead, on a worker that makes samples ahead (its rings sized at
// start, one FIFO priority below a real-time loop) under the same set-boundary logic, failing at the same read.
#include "hal/sim_daq.hpp"

#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <pthread.h>
#include <sched.h>
#include <thread>

#include "core/error.hpp"

namespace stc::hal {
namespace {

/// The plant's words for the exception being handled, after `what` (the call that failed), into `out`.
void describe_current(const char* what, FaultText& out) noexcept {
  try {
    throw;
  } catch (const std::exception& e) {
    out.set(what, e.what());
  } catch (...) {
    out.set(what, "an unknown failure");
  }
}

}  // namespace

/// The worker of run_ahead: the loop thread queues each sample's command (write) and takes made samples
/// (read); the worker pushes commands into the plant as its actuator takes them and advances whenever the
/// plant has what the next sample needs and the sample ring has room. Both rings are sized once at start.
struct SimDaq::Ahead {
  sim::Plant* plant = nullptr;
  std::mutex mu;
  std::condition_variable cv;      // any change: a command queued, a sample made or taken, stop
  std::vector<double> commands;    // ring of queued commands
  std::uint64_t cmd_in = 0, cmd_out = 0;
  struct Made {
    Reading reading;
    Truth truth;
    bool ok = true;
  };
  std::vector<Made> samples;       // ring of made samples
  std::uint64_t made = 0, taken = 0;
  bool quit = false;
  bool refused = false;  // a command the plant refused: the next sample reports the failure
  FaultText why;         // the worker's failure, in the plant's words (read by the loop once made says so)
  std::thread worker;

  void run(SimDaq& daq) {
    // Below the loop: a real-time loop thread (SCHED_FIFO, which this thread inherits) must preempt the
    // plant's computation the moment its tick is due, or the lead would cost wake latency instead of saving
    // compute. Best effort: without the privilege the policy stays as it was.
    int policy = 0;
    sched_param sp{};
    if (pthread_getschedparam(pthread_self(), &policy, &sp) == 0 && policy == SCHED_FIFO && sp.sched_priority > 1) {
      sp.sched_priority -= 1;
      pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    }
    std::unique_lock<std::mutex> lock(mu);
    while (!quit) {
      bool progressed = false;
      // Every queued command the actuator can take now (it takes one beyond its current interval).
      while (!refused && cmd_out < cmd_in && plant->can_push()) {
        double cmd = commands[cmd_out % commands.size()];
        if (daq.emergency_.load(std::memory_order_relaxed)) cmd = daq.emergency_deg_.load(std::memory_order_relaxed);
        ++cmd_out;
        try {
          plant->push_command(cmd);
        } catch (...) {  // a non-finite command: as the synchronous path, the device fails at this sample
          describe_current("the plant refused the command: ", why);
          refused = true;
          break;
        }
        progressed = true;
      }
      if (refused || (plant->can_advance() && made - taken < samples.size())) {
        if (made - taken >= samples.size()) {  // no room to report the failure yet
          cv.wait(lock);
          continue;
        }
        Made& m = samples[made % samples.size()];
        lock.unlock();  // the expensive part runs without the lock: the loop may queue and take meanwhile
        bool ok = !refused;
        try {
          if (ok) plant->advance();
        } catch (...) {
          describe_current("the plant failed: ", why);
          ok = false;
        }
        if (ok) ok = daq.sample_into(m.reading, m.truth, why);
        m.ok = ok;
        lock.lock();
        ++made;
        cv.notify_all();
        if (!ok) return;  // the device is gone: the loop reads the failure and goes safe
        continue;
      }
      if (!progressed) cv.wait(lock);
    }
  }
};

SimDaq::SimDaq(const SimDaqConfig& config) : cfg_(config) {
  require_param(cfg_.samples_per_set >= 1 && cfg_.samples_per_set <= 1000, "samples_per_set",
                static_cast<double>(cfg_.samples_per_set), "1 <= samples_per_set <= 1000");
  if (cfg_.reduced) plant_ = std::make_unique<sim::ReducedPlant>(cfg_.plant, cfg_.reduced);
  else if (cfg_.sequence) plant_ = std::make_unique<sim::RunSequence>(cfg_.plant, *cfg_.sequence);
  else plant_ = std::make_unique<sim::Plant>(cfg_.plant);
  ao_.assign(cfg_.samples_per_set, 0.0);
}

SimDaq::~SimDaq() { stop(); }

void SimDaq::stop() noexcept {
  if (!ahead_) return;
  {
    std::lock_guard<std::mutex> lock(ahead_->mu);
    ahead_->quit = true;
  }
  ahead_->cv.notify_all();
  if (ahead_->worker.joinable()) ahead_->worker.join();
  ahead_.reset();
}

void SimDaq::start(const control::Command& initial) {
  stop();
  plant_->reset(initial.phi_cmd_deg);
  ao_.assign(cfg_.samples_per_set, initial.phi_cmd_deg);
  last_applied_deg_ = initial.phi_cmd_deg;
  emergency_ = false;
  failed_ = false;
  fault_.clear();
  auto* quasi1d = dynamic_cast<sim::Plant*>(plant_.get());
  if (!cfg_.run_ahead || quasi1d == nullptr) return;
  ahead_ = std::make_unique<Ahead>();
  ahead_->plant = quasi1d;
  const std::size_t lead = quasi1d->run_ahead_samples();
  ahead_->commands.assign(2 * cfg_.samples_per_set + lead + 2, 0.0);
  ahead_->samples.resize(lead + cfg_.samples_per_set + 1);
  queue_set(ao_);  // the first set plays the initial command
  ahead_->worker = std::thread([this] { ahead_->run(*this); });
}

bool SimDaq::sample_into(Reading& r, Truth& o, FaultText& why) {
  const sim::DaqFrame& f = plant_->read();
  r.volts = f.volts;
  r.counts = f.counts;
  cfg_.channels.to_sample(plant_->time_s(), r.volts, r.sample);
  try {
    const sim::FlowTruth t = plant_->truth();
    o.x_le_in = t.x_le_in;
    o.p_bp_psia = t.p_bp_psia;
    o.p0_psia = t.p0_psia;
    o.phi_deg = plant_->phi_deg();
    o.mdot_bleed_kg_s = t.mdot_bleed_kg_s;
    o.formed = t.formed;
    o.unstarted = t.unstarted;
    o.p_station_psia = t.p_station_psia;
  } catch (...) {
    describe_current("the plant's truth failed: ", why);
    return false;
  }
  return true;
}

void SimDaq::queue_set(std::span<const double> ao) {
  // The set-boundary logic of the synchronous path, applied as the commands are queued.
  std::unique_lock<std::mutex> lock(ahead_->mu);
  for (std::size_t j = 0; j < ao.size(); ++j) {
    // The ring holds two sets and the lead: full only if the worker has stopped taking (it has failed).
    if (ahead_->cmd_in - ahead_->cmd_out >= ahead_->commands.size()) return;
    double cmd = ao[j];
    double held = cmd;
    if (cfg_.set_boundary_glitch && j == 0) {
      held = last_applied_deg_;
      cmd = held - cfg_.glitch_deg;
    }
    last_applied_deg_ = held;
    ahead_->commands[ahead_->cmd_in % ahead_->commands.size()] = cmd;
    ++ahead_->cmd_in;
  }
  lock.unlock();
  ahead_->cv.notify_all();
}

IoStatus SimDaq::read(std::span<Reading> out, std::span<Truth> truth) noexcept {
  if (failed_) return IoStatus::device_error;  // fault_ still says why
  IoStatus status = IoStatus::ok;
  for (std::size_t j = 0; j < out.size(); ++j) {
    if (ahead_) {
      std::unique_lock<std::mutex> lock(ahead_->mu);
      ahead_->cv.wait(lock, [&] { return ahead_->made > ahead_->taken; });
      const Ahead::Made& m = ahead_->samples[ahead_->taken % ahead_->samples.size()];
      if (!m.ok) {
        failed_ = true;
        fault_ = ahead_->why;
        return IoStatus::device_error;
      }
      out[j] = m.reading;
      if (j < truth.size()) truth[j] = m.truth;
      ++ahead_->taken;
      lock.unlock();
      ahead_->cv.notify_all();
    } else {
      double cmd = ao_[j % ao_.size()];
      double held = cmd;  // what the output holds after this sample (the glitch's dip is not held)
      if (cfg_.set_boundary_glitch && j == 0) {
        held = last_applied_deg_;
        cmd = held - cfg_.glitch_deg;
      }
      if (emergency_.load(std::memory_order_relaxed)) cmd = held = emergency_deg_.load(std::memory_order_relaxed);
      try {
        plant_->step(cmd);
      } catch (...) {  // a solver failure: the device is gone, the loop goes safe
        describe_current("the plant failed: ", fault_);
        failed_ = true;
        return IoStatus::device_error;
      }
      last_applied_deg_ = held;
      Truth scratch;
      if (!sample_into(out[j], j < truth.size() ? truth[j] : scratch, fault_)) {
        failed_ = true;
        return IoStatus::device_error;
      }
    }
    for (double v : out[j].volts)
      if (std::isnan(v)) status = IoStatus::dropout;
  }
  return status;
}

IoStatus SimDaq::write(std::span<const control::Command> commands) noexcept {
  for (std::size_t j = 0; j < ao_.size(); ++j)
    ao_[j] = commands.empty() ? ao_[j] : commands[j < commands.size() ? j : commands.size() - 1].phi_cmd_deg;
  if (ahead_) {
    // The synchronous path refuses a non-finite command at the next read (the plant throws as it is
    // pushed); the worker would meet it only later, so the refusal is made here, at the same read.
    for (double v : ao_)
      if (!std::isfinite(v) && !failed_) {
        failed_ = true;
        fault_.set("the plant refused the command: a non-finite ramp angle");
      }
    if (!failed_) queue_set(ao_);
  }
  return IoStatus::ok;
}

IoStatus SimDaq::emergency(const control::Command& c) noexcept {
  emergency_deg_.store(c.phi_cmd_deg, std::memory_order_relaxed);
  emergency_.store(true, std::memory_order_release);
  return IoStatus::ok;  // the plant's actuator takes it at its next sample, failed or not
}

}  // namespace stc::hal
