#include "apps/training_log.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "apps/report/run_report.h"
#include "common/atomic_file.h"
#include "common/input_file.h"

namespace t2m::apps {
namespace {

double Metric(const rl::IterationStats& s, const std::string& name) {
  for (const auto& [key, value] : s.env_metrics)
    if (key == name) return value;
  return 0;
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

}  // namespace

std::string CsvHeader(const rl::IterationStats& s) {
  std::string h =
      "iteration,env_steps,steps_per_s,mean_reward,episode_return,actor_loss,"
      "critic_loss,bounds_loss,entropy,kl,lr,t_physics,t_inference,t_update,"
      "bc_loss";
  for (const auto& [name, value] : s.env_metrics) h += "," + name;
  // Added 2026-12 at the end, so rows of older runs stay aligned on resume.
  return h +
         ",t_forward,t_backward,t_optimizer,t_wait,policy_lag,wall_s,"
         "t_allreduce,sim_s_per_s\n";
}

std::string CsvRow(const rl::IterationStats& s, double wall_seconds,
                   double policy_dt) {
  char buffer[512];
  std::snprintf(
      buffer, sizeof(buffer),
      "%ld,%ld,%.1f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%.4f,%.4f,"
      "%.6g",
      s.iteration, s.env_steps, s.steps_per_second, s.mean_reward,
      s.episode_return, s.actor_loss, s.critic_loss, s.bounds_loss, s.entropy,
      s.kl, s.learning_rate, s.seconds_physics, s.seconds_inference,
      s.seconds_update, s.bc_loss);
  std::string row = buffer;
  for (const auto& [name, value] : s.env_metrics) {
    std::snprintf(buffer, sizeof(buffer), ",%.6g", value);
    row += buffer;
  }
  std::snprintf(buffer, sizeof(buffer),
                ",%.4f,%.4f,%.4f,%.4f,%ld,%.1f,%.4f,%.1f\n", s.seconds_forward,
                s.seconds_backward, s.seconds_optimizer, s.seconds_wait,
                s.policy_lag, wall_seconds, s.seconds_allreduce,
                s.steps_per_second * policy_dt);
  return row + buffer;
}

KeptRows KeepRowsUpTo(const std::string& path, long iteration) {
  std::ifstream in(path);
  std::string line;
  KeptRows kept;
  int wall_column = -1;
  bool first = true;
  while (std::getline(in, line)) {
    if (first) {
      const auto names = SplitCsv(line);
      const auto it = std::find(names.begin(), names.end(), "wall_s");
      if (it != names.end()) wall_column = static_cast<int>(it - names.begin());
      first = false;
      continue;
    }
    long row_iteration = 0;
    try {
      row_iteration = std::stol(line.substr(0, line.find(',')));
    } catch (const std::exception&) {
      throw std::runtime_error(path + ": damaged row '" + line.substr(0, 40) +
                               "' (not an iteration number)");
    }
    if (row_iteration > iteration) continue;
    kept.rows += line + "\n";
    const auto fields = SplitCsv(line);
    if (wall_column >= 0 && wall_column < static_cast<int>(fields.size()))
      kept.last_wall_s = std::strtod(fields[wall_column].c_str(), nullptr);
  }
  return kept;
}

void SuccessWindow::Add(const rl::IterationStats& s) {
  counts_.emplace_back(Metric(s, "episodes_done"),
                       Metric(s, "episodes_revolved"));
  while (static_cast<int>(counts_.size()) > window_) counts_.pop_front();
}

double SuccessWindow::Rate() const {
  double done = 0, revolved = 0;
  for (const auto& [d, r] : counts_) {
    done += d;
    revolved += r;
  }
  return done > 0 ? revolved / done : -1;
}

void PrintProgress(const rl::IterationStats& s, double success,
                   long start_steps, long total, double elapsed,
                   double policy_dt) {
  const double fraction = std::min(1.0, double(s.env_steps) / total);
  const int width = 24, filled = static_cast<int>(fraction * width);
  const double done = double(s.env_steps - start_steps);
  const double eta =
      done > 0 ? elapsed * std::max(0.0, double(total - s.env_steps)) / done
               : 0;
  char success_text[32] = "success -";
  if (success >= 0)
    std::snprintf(success_text, sizeof(success_text), "success %.2f", success);
  const bool terminal = isatty(1);
  std::printf(
      "%s[%s%s] %3.0f%% it %ld | %.2fM/%.2fM steps | %.0f steps/s (%.0f "
      "sim-s/s) | ETA %02d:%02d | return %.1f | RS %.4f | %s%s",
      terminal ? "\r" : "", std::string(filled, '#').c_str(),
      std::string(width - filled, '.').c_str(), 100 * fraction, s.iteration,
      s.env_steps / 1e6, total / 1e6, s.steps_per_second,
      s.steps_per_second * policy_dt, int(eta) / 60, int(eta) % 60,
      s.episode_return, Metric(s, "rs"), success_text, terminal ? "" : "\n");
  std::fflush(stdout);
}

void RecordMachine(const std::string& path, long env_steps) {
  std::string text;
  if (std::filesystem::exists(path))
    text = common::ReadInputFile(path, "the run's machine record");
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  text += std::string("session: ") + stamp + " at env step " +
          std::to_string(env_steps) + "\n" + DescribeMachine();
  common::WriteFileAtomically(path, text);
}

}  // namespace t2m::apps
