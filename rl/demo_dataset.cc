#include "rl/demo_dataset.h"
#include "common/input_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace t2m::rl {
namespace {

int CountPrefix(const std::vector<std::string>& columns,
                const std::string& prefix) {
  int n = 0;
  for (const auto& c : columns) n += c.rfind(prefix, 0) == 0;
  return n;
}

DemoDataset LoadDemoFile(const std::string& where, int obs_dim, int state_dim,
                         int action_dim, double gamma, double reward_scale) {
  std::string path = where;
  if (std::filesystem::is_directory(path)) path += "/demos.csv";
  std::ifstream in = common::OpenInputFileOrRuntimeError(path, "demos");
  auto fail = [&](long line, const std::string& what) {
    throw std::runtime_error("demos " + path + ":" + std::to_string(line) +
                             ": " + what);
  };
  std::string text;
  if (!std::getline(in, text)) fail(1, "empty file");
  std::vector<std::string> columns;
  {
    std::istringstream header(text);
    for (std::string c; std::getline(header, c, ',');) columns.push_back(c);
  }
  const int n_obs = CountPrefix(columns, "obs_"),
            n_state = CountPrefix(columns, "state_"),
            n_act = CountPrefix(columns, "act_");
  if (columns.size() < 5 || columns[0] != "episode" || n_act == 0)
    fail(1, "not a tac2motion demos.csv (header)");
  if (n_obs != obs_dim || n_state != state_dim || n_act != action_dim)
    fail(1, "demos have " + std::to_string(n_obs) + " observation / " +
                std::to_string(n_state) + " state / " + std::to_string(n_act) +
                " action values; this env has " + std::to_string(obs_dim) +
                " / " + std::to_string(state_dim) + " / " +
                std::to_string(action_dim) +
                " (record them with the same env config, e.g. `tac2motion gait "
                "--config <training config>`)");
  const size_t width = 2 + n_obs + n_state + n_act + 3;
  if (columns.size() != width) fail(1, "unexpected columns");
  std::vector<float> obs, states, actions, rewards;
  std::vector<int> episode;
  std::vector<char> done;
  long line = 1;
  std::vector<double> v(width);
  double last_step = -1;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty()) continue;
    const char* p = text.c_str();
    for (size_t i = 0; i < width; ++i) {
      char* end = nullptr;
      v[i] = std::strtod(p, &end);
      if (end == p || !std::isfinite(v[i]))
        fail(line, "bad value in column " + columns[i]);
      p = end;
      if (i + 1 < width) {
        if (*p != ',')
          fail(line, "expected " + std::to_string(width) + " columns");
        ++p;
      }
    }
    // Episode ids are non-negative integers in blocks, steps count up by
    // one within an episode: shuffled rows would mix the discounted returns.
    if (v[0] < 0 || v[0] != std::floor(v[0]) || v[0] > 1e9)
      fail(line, "episode id " + std::to_string(v[0]) +
                     " is not a non-negative integer");
    const int id = static_cast<int>(v[0]);
    const bool same = !episode.empty() && episode.back() == id;
    if (!episode.empty() && !same && id < episode.back())
      fail(line, "episode " + std::to_string(id) + " after episode " +
                     std::to_string(episode.back()) +
                     " (rows must be in recording order)");
    if (same ? v[1] != last_step + 1 : v[1] != 0)
      fail(line, "step " + std::to_string(v[1]) + " of episode " +
                     std::to_string(id) + " out of order (expected " +
                     std::to_string(same ? last_step + 1 : 0.0) + ")");
    last_step = v[1];
    episode.push_back(id);
    size_t at = 2;
    for (int i = 0; i < n_obs; ++i) obs.push_back(static_cast<float>(v[at++]));
    for (int i = 0; i < n_state; ++i)
      states.push_back(static_cast<float>(v[at++]));
    for (int i = 0; i < n_act; ++i)
      actions.push_back(static_cast<float>(v[at++]));
    rewards.push_back(static_cast<float>(v[at] * reward_scale));
    done.push_back(v[at + 2] != 0);
  }
  const long n = static_cast<long>(episode.size());
  if (n == 0) fail(line, "no demonstration rows");
  // Discounted returns, backwards within each episode.
  std::vector<float> returns(n);
  DemoDataset d;
  double g = 0;
  for (long t = n - 1; t >= 0; --t) {
    const bool last = t == n - 1 || episode[t + 1] != episode[t] || done[t];
    g = rewards[t] + (last ? 0.0 : gamma * g);
    returns[t] = static_cast<float>(g);
    if (last) ++d.episodes;
  }
  auto tensor = [](std::vector<float>& data, long rows, long cols) {
    return torch::from_blob(data.data(), {rows, cols}, torch::kFloat32).clone();
  };
  d.obs = tensor(obs, n, n_obs);
  d.states = tensor(states, n, n_state);
  d.actions = tensor(actions, n, n_act).clamp(-1, 1);
  d.returns = torch::from_blob(returns.data(), {n}, torch::kFloat32).clone();
  return d;
}

}  // namespace

DemoDataset LoadDemos(const std::string& where, int obs_dim, int state_dim,
                      int action_dim, double gamma, double reward_scale) {
  std::vector<DemoDataset> parts;
  std::stringstream list(where);
  for (std::string path; std::getline(list, path, ',');)
    if (!path.empty())
      parts.push_back(LoadDemoFile(path, obs_dim, state_dim, action_dim, gamma,
                                   reward_scale));
  if (parts.empty()) throw std::runtime_error("demos: no path given");
  if (parts.size() == 1) return parts.front();
  // Returns were discounted within each file's episodes, so files append.
  DemoDataset all;
  std::vector<torch::Tensor> obs, states, actions, returns;
  for (const DemoDataset& d : parts) {
    obs.push_back(d.obs);
    states.push_back(d.states);
    actions.push_back(d.actions);
    returns.push_back(d.returns);
    all.episodes += d.episodes;
  }
  all.obs = torch::cat(obs);
  all.states = torch::cat(states);
  all.actions = torch::cat(actions);
  all.returns = torch::cat(returns);
  return all;
}

}  // namespace t2m::rl
