// benchmarks/paper_table.sh end to end on a budget of two iterations: a run
// stopped before its first checkpoint starts over (it cannot be resumed), a
// finished run is evaluated and written to the tables (with its reward
// breakdown) and to the record, a run in the record is not trained again,
// and a second call redoes nothing. The real script, trainer and
// evaluation, as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/cli_helpers.h"

namespace t2m {
namespace {

namespace fs = std::filesystem;

Result RunScript(const std::string& out, const std::string& record) {
  // The script reads configs/ and notebooks/ relative to the repository.
  const std::string command = std::string("cd '") + T2M_SOURCE_DIR +
                              "' && bash benchmarks/paper_table.sh 8192 8192 "
                              "build '" +
                              out + "'";
  // Two calls within the test's 300 s.
  return RunCommand(
      {"/bin/bash", "-c", command}, 140,
      {std::string("T2M_BIN=") + T2M_BINARY,
       "T2M_ONLY=tac2motion/(cylinder|hexagon)/s1|mpc/cylinder", "T2M_SEEDS=1",
       "T2M_MODEL_BASED=mpc:2", "T2M_RECORD=" + record});
}

// The comma-separated fields of the line of `text` that starts with
// `prefix` (empty when there is none).
std::vector<std::string> RowFields(const std::string& text,
                                   const std::string& prefix) {
  const size_t at = text.find("\n" + prefix);
  if (at == std::string::npos) return {};
  std::vector<std::string> fields;
  std::stringstream line(text.substr(at + 1, text.find('\n', at + 1) - at - 1));
  for (std::string field; std::getline(line, field, ',');)
    fields.push_back(field);
  if (!text.empty() && text[text.find('\n', at + 1) - 1] == ',')
    fields.emplace_back();  // getline drops a trailing empty field
  return fields;
}

// The v1 record's columns; the script writes these and the per-agent and
// robustness ones after them, and still reads records without those.
constexpr char kRecordHeader[] =
    "method,size,shape,seed,rs,rt,sr,env_steps,wall_s,median_rate_s\n";
constexpr char kNewRecordHeader[] =
    "method,size,shape,seed,rs,rt,sr,env_steps,wall_s,median_rate_s,rt_std,"
    "rt_agents,agents,robust_bands,robust_ok,robust_rs,rot_score,rs_per_s\n";

// The curves record's columns (benchmarks/paper_curves.py).
constexpr char kCurvesHeader[] =
    "method,shape,seed,finished,env_steps,wall_s,rs,episodes_done,"
    "episodes_revolved\n";

// eval.csv's columns, as `tac2motion eval --csv` writes them.
constexpr char kEvalHeader[] =
    "method,shape,agents,rs_mean,rs_std,rt_mean,rt_std,rt_count,sr_mean,"
    "rs_per_s\n";

// benchmarks/paper_table.py alone: OUT BUDGET HYBRID_BUDGET [RECORD [SIM2SIM]].
Result RunTables(const std::vector<std::string>& args) {
  std::vector<std::string> command = {
      "/usr/bin/python3",
      std::string(T2M_SOURCE_DIR) + "/benchmarks/paper_table.py"};
  command.insert(command.end(), args.begin(), args.end());
  return RunCommand(command, 60, {});
}

TEST(PaperTableScript,
     RestartsARunStoppedBeforeItsFirstCheckpointAndSkipsFinishedOnes) {
  const std::string out = Dir() + "/paper_table";
  const std::string run = out + "/tac2motion/cylinder/s1";
  const std::string record = Dir() + "/paper_table_runs.csv";
  fs::remove_all(out);
  // What a stop before the first checkpoint leaves: the metrics header only.
  fs::create_directories(run);
  std::ofstream(run + "/metrics.csv") << "iteration,steps\n";
  // A run finished on another machine: only its row is here.
  std::ofstream(record) << kRecordHeader
                        << "tac2motion,40 mm,hexagon,1,0.0616,1.82,1,"
                           "4001792,2634,1944\n";
  // Its curve, kept in the curves record beside the runs record.
  const std::string curves_record = Dir() + "/paper_table_runs_curves.csv";
  std::ofstream(curves_record)
      << kCurvesHeader << "tac2motion,hexagon,1,1,4096,2.1,0.0123,0,0\n";

  const Result first = RunScript(out, record);
  ASSERT_EQ(first.rc, 0) << first.output;
  EXPECT_NE(first.output.find(
                "tac2motion/cylinder/s1: training to 8192 steps --force"),
            std::string::npos)
      << first.output;
  EXPECT_NE(first.output.find("tac2motion/hexagon/s1: in " + record),
            std::string::npos)
      << first.output;
  EXPECT_FALSE(fs::exists(out + "/tac2motion/hexagon/s1"));
  EXPECT_TRUE(fs::exists(run + "/done"));
  ASSERT_TRUE(fs::exists(run + "/eval.csv"));
  const std::string table = Slurp(out + "/paper_table.csv");
  EXPECT_NE(table.find("Tac2Motion,40 mm,cylinder,sr,"), std::string::npos)
      << table;
  // The recorded run's figures are in the table as they were recorded.
  EXPECT_NE(table.find("Tac2Motion,40 mm,hexagon,rs,0.0616,0,1,"),
            std::string::npos)
      << table;
  // The record now holds both runs: the new one is kept with the code.
  const std::string rows = Slurp(record);
  EXPECT_EQ(rows.rfind(kNewRecordHeader, 0), 0u) << rows;
  EXPECT_NE(rows.find("\ntac2motion,40 mm,cylinder,1,"), std::string::npos)
      << rows;
  EXPECT_NE(rows.find("\ntac2motion,40 mm,hexagon,1,0.0616,1.82,1,4001792,"),
            std::string::npos)
      << rows;
  // The curves record keeps the recorded curve and gains the new run's, and
  // the notebook's curves draw both.
  const std::string kept = Slurp(curves_record);
  EXPECT_EQ(kept.rfind(kCurvesHeader, 0), 0u) << kept;
  EXPECT_NE(kept.find("\ntac2motion,hexagon,1,1,4096,2.1,0.0123,0,0\n"),
            std::string::npos)
      << kept;
  EXPECT_NE(kept.find("\ntac2motion,cylinder,1,1,4096,"), std::string::npos)
      << kept;
  const std::string drawn = Slurp(out + "/paper_table_curves.csv");
  EXPECT_NE(drawn.find("\ntac2motion,hexagon,1,1,4096,2.1,0.0123,"),
            std::string::npos)
      << drawn;
  EXPECT_NE(drawn.find("\ntac2motion,cylinder,1,1,8192,"), std::string::npos)
      << drawn;
  // The model-based row: evaluated with its 2 agents, nothing trained.
  const std::vector<std::string> mpc = RowFields(rows, "mpc,40 mm,cylinder,1,");
  ASSERT_EQ(mpc.size(), 18u) << rows;
  EXPECT_EQ(mpc[7], "0");   // env_steps
  EXPECT_EQ(mpc[12], "2");  // agents
  // The paper's RS (clamped) is at most the unclamped one and the clamp.
  EXPECT_LE(std::stod(mpc[16]), std::stod(mpc[4]) + 1e-9);  // rot_score
  EXPECT_LE(std::stod(mpc[16]), 0.02);
  EXPECT_GT(std::stod(mpc[17]), 0);  // rs_per_s
  EXPECT_NE(
      table.find("MPC (model-based: Ipopt plan + tracking),40 mm,cylinder,"
                 "rs,"),
      std::string::npos)
      << table;
  // The finished run's page, written by the script.
  EXPECT_TRUE(fs::exists(run + "/report.html"));
  // The reward breakdown names the run and the steps it reached.
  const std::string markdown = Slurp(out + "/paper_table.md");
  EXPECT_NE(markdown.find("Per-agent spread"), std::string::npos) << markdown;
  const auto terms = markdown.find("Reward per step by term");
  ASSERT_NE(terms, std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| tac2motion/cylinder/s1 (0.0M) | ", terms),
            std::string::npos)
      << markdown;

  const auto evaluated = fs::last_write_time(run + "/eval.csv");
  const Result second = RunScript(out, record);
  ASSERT_EQ(second.rc, 0) << second.output;
  EXPECT_EQ(second.output.find("training to"), std::string::npos)
      << second.output;
  EXPECT_EQ(fs::last_write_time(run + "/eval.csv"), evaluated);
}

// A damaged record stops the tables with the file and line, not a traceback.
TEST(PaperTableScript, MalformedRecordRowIsOneLineNamingIt) {
  const std::string out = Dir() + "/paper_table_bad_record";
  const std::string record = out + "/record.csv";
  fs::create_directories(out);
  std::ofstream(record) << kRecordHeader
                        << "baseline,40 mm,square,1,0.001,,0,4001792,996,936\n"
                        << "baseline,40 mm,square,2,not-a-number,,0,1,1,1\n";
  const Result r = RunTables({out, "4000000", "2000000", record});
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(
      r.output.find("paper_table.py: " + record + ":3: malformed run row"),
      std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
}

// A damaged curves record stops the tables with its file and line too, and
// leaves the runs record as it was.
TEST(PaperTableScript, MalformedCurveRowIsOneLineNamingIt) {
  const std::string out = Dir() + "/paper_table_bad_curves";
  const std::string record = out + "/record.csv";
  const std::string curves = out + "/record_curves.csv";
  fs::create_directories(out);
  const std::string runs = std::string(kRecordHeader) +
                           "baseline,40 mm,square,1,0.001,,0,4001792,996,936\n";
  std::ofstream(record) << runs;
  std::ofstream(curves) << kCurvesHeader
                        << "baseline,square,1,1,4096,2.0,0.001,0,0\n"
                        << "baseline,square,1,1,8192,4.0,0.002,0\n";
  const Result r = RunTables({out, "4000000", "2000000", record});
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("paper_table.py: " + curves +
                          ":3: malformed curve row (8 fields, not 9)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
  EXPECT_EQ(Slurp(record), runs);
}

// Transfer runs need a record to keep their rows: said in one line, before
// anything is trained.
TEST(PaperTableScript, Sim2SimWithoutARecordIsOneLine) {
  const std::string out = Dir() + "/paper_table_no_sim2sim_record";
  fs::remove_all(out);
  const Result r = RunCommand(
      {"/bin/bash", "-c",
       std::string("cd '") + T2M_SOURCE_DIR +
           "' && bash benchmarks/paper_table.sh 8192 8192 build '" + out + "'"},
      60, {std::string("T2M_BIN=") + T2M_BINARY, "T2M_SIM2SIM_EPISODES=2"});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("paper_table: T2M_SIM2SIM_EPISODES needs "
                          "T2M_SIM2SIM_RECORD"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// A config the selected runs need and T2M_CONFIGS lacks is named in one
// line before anything runs (it once stopped a night's runs at the baseline
// on the square, after the runs before it).
TEST(PaperTableScript, AMissingConfigIsOneLineBeforeAnyRun) {
  const std::string out = Dir() + "/paper_table_missing_config";
  const std::string configs = Dir() + "/paper_table_configs";
  fs::remove_all(out);
  fs::remove_all(configs);
  fs::create_directories(configs);
  for (const char* shape : {"cylinder", "square", "hexagon"}) {
    const std::string name = std::string("tac2motion_") + shape + ".yaml";
    fs::copy_file(fs::path(T2M_SOURCE_DIR) / "configs/v2" / name,
                  fs::path(configs) / name);
  }
  const Result r = RunCommand(
      {"/bin/bash", "-c",
       std::string("cd '") + T2M_SOURCE_DIR +
           "' && bash benchmarks/paper_table.sh 8192 8192 build '" + out + "'"},
      60,
      {std::string("T2M_BIN=") + T2M_BINARY, "T2M_CONFIGS=" + configs,
       "T2M_SEEDS=1", "T2M_ONLY=hybrid/cylinder|baseline/square"});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(
      r.output.find("paper_table: no config " + configs +
                    "/baseline_square.yaml (T2M_CONFIGS=" + configs + ")\n"),
      std::string::npos)
      << r.output;
  // Only the selected runs' configs: the baseline on the cylinder is not one.
  EXPECT_EQ(r.output.find("baseline_cylinder"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// The sections beyond the paper's layout, from run folders made here: each
// seed's SR and RT spread, the robustness bands held, and the transfer
// table of a sim2sim record, with their targets checked.
TEST(PaperTableScript, SpreadRobustnessAndTransferAreAggregatedOverSeeds) {
  const std::string out = Dir() + "/paper_table_sections";
  fs::remove_all(out);
  for (int seed : {1, 2}) {
    const std::string run = out + "/hybrid/cylinder/s" + std::to_string(seed);
    fs::create_directories(run);
    std::ofstream(run + "/done").close();  // the finished-run marker
    std::ofstream(run + "/eval.csv")
        << kEvalHeader << "x,cylinder,100,0.05,0.01,2.0,"
        << (seed == 1 ? "0.4" : "0.6") << "," << (seed == 1 ? 30 : 50) << ","
        << (seed == 1 ? "0.2" : "0.6") << ",0.5\n";
    // Seed 1 holds one band of two, seed 2 both.
    std::ofstream(run + "/robustness.csv")
        << "band,in_distribution,shape,sr,rs,rs_per_s,rt,rt_std,rt_count,"
           "agents\n"
        << "\"nominal\",1,cylinder,0.6,0.05,0.5,2,0.4,30,100\n"
        << "\"lid friction x2\",0,cylinder," << (seed == 1 ? "0.1" : "0.7")
        << ",0.03,0.3,3,0.5,10,100\n";
  }
  const std::string sim2sim = out + "/sim2sim.csv";
  std::ofstream(sim2sim)
      << "controller,lid,rate_hz,reality,episodes,rs_rad_s,sr,rt_s,rt_n,"
         "rejected,watchdog_trips,dropped_by_link,deadline_misses,"
         "physics_resets\n"
      << "deployable_hybrid_cylinder_s1,cylinder,10,nominal,20,0.50,0.9,2,"
         "18,0,0,0,0,0\n"
      << "deployable_hybrid_cylinder_s1,cylinder,10,coupled,20,0.40,0.6,2,"
         "12,0,0,0,0,0\n"
      << "deployable_hybrid_cylinder_s1,cylinder,10,latency_60ms,20,0.10,0.0,"
         ",0,0,0,0,0,0\n"
      << "tac2motion_square_s1,square,10,nominal,10,0.52,0.0,,0,0,0,0,0,0\n"
      << "tac2motion_square_s1,square,10,trained,10,0.40,0.0,,0,0,0,0,0,0\n"
      << "not_a_run_name,cylinder,10,nominal,20,0.9,1.0,1,20,0,0,0,0,0\n";
  const std::string record = out + "/record.csv";
  const Result r = RunTables({out, "4000000", "2000000", record, sim2sim});
  ASSERT_EQ(r.rc, 0) << r.output;
  const std::string md = Slurp(out + "/paper_table.md");
  // SR per seed in seed order; RT std 0.5 = mean(0.4, 0.6).
  EXPECT_NE(md.find("| 0.20 / 0.60 | 0.50 (30/100, 50/100) |"),
            std::string::npos)
      << md;
  // Bands held: 0.5 and 1.0 → 0.75 ± 0.35 over 2 seeds, of 2 bands.
  EXPECT_NE(md.find("0.75 ± 0.35 (2; of 2)"), std::string::npos) << md;
  EXPECT_NE(md.find("SR >= 0.5 on 75% of the bands (average over shapes) "
                    "against >= 80%: not reached"),
            std::string::npos)
      << md;
  // Transfer: 2 of 3 realities; RS range; nominal; no trained reality
  // measured; the unnamed controller is not a run of the table.
  EXPECT_NE(md.find("| deployable_hybrid/cylinder/s1 | 2/3 | 0.10–0.50 | "
                    "0.90 / 0.50 | – | 20 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("SR >= 0.5 in 67% of the realities against >= 70%: not "
                    "reached"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("not_a_run_name"), std::string::npos) << md;
  // A method name with a digit is a run of the table too; its trained
  // reality has its own column and is not counted among the realities.
  EXPECT_NE(md.find("| tac2motion/square/s1 | 0/1 | 0.52–0.52 | 0.00 / 0.52 | "
                    "0.00 / 0.40 | 10 |"),
            std::string::npos)
      << md;
  // The record keeps the spread and the bands per run.
  const std::vector<std::string> row =
      RowFields(Slurp(record), "hybrid,40 mm,cylinder,2,");
  ASSERT_EQ(row.size(), 18u);  // rot_score and rs_per_s empty: not in the CSV
  EXPECT_EQ(row[10], "0.6");   // rt_std
  EXPECT_EQ(row[11], "50");    // rt_agents
  EXPECT_EQ(row[13], "2");     // robust_bands
  EXPECT_EQ(row[14], "2");     // robust_ok
}

// Tac2Motion against the baseline per shape, in SR and in RS, against the
// seed spread: RS separates where SR is 0 for both, and one seed on a side
// is named as having no spread rather than judged.
TEST(PaperTableScript, TheMarginOverTheBaselineIsJudgedAgainstTheSeedSpread) {
  const std::string out = Dir() + "/paper_table_separation";
  fs::remove_all(out);
  // {method, shape, seed, rs}; SR 0 everywhere.
  struct Run {
    const char* method;
    const char* shape;
    int seed;
    double rs;
  };
  for (const Run& run : {Run{"tac2motion", "cylinder", 1, 0.040},
                         Run{"tac2motion", "cylinder", 2, 0.050},
                         Run{"baseline", "cylinder", 1, 0.010},
                         Run{"baseline", "cylinder", 2, 0.012},
                         Run{"tac2motion", "square", 1, 0.030},
                         Run{"tac2motion", "square", 2, 0.002},
                         Run{"baseline", "square", 1, 0.010},
                         Run{"baseline", "square", 2, 0.012},
                         Run{"tac2motion", "hexagon", 1, 0.050},
                         Run{"baseline", "hexagon", 1, 0.005}}) {
    const fs::path dir = fs::path(out) / run.method / run.shape /
                         ("s" + std::to_string(run.seed));
    fs::create_directories(dir);
    std::ofstream((dir / "done").string()).close();
    std::ofstream((dir / "eval.csv").string())
        << kEvalHeader << "x," << run.shape << ",100," << run.rs
        << ",0.01,,,0,0," << run.rs * 10 << "\n";
  }
  const Result r = RunTables({out, "4000000", "2000000"});
  ASSERT_EQ(r.rc, 0) << r.output;
  const std::string md = Slurp(out + "/paper_table.md");
  // Cylinder: RS +0.034 against stds 0.0071 + 0.0014.
  EXPECT_NE(md.find("- cylinder: Tac2Motion − baseline SR +0.00, seed spread "
                    "(sum of stds) 0.00 over 2/2 seeds: not separated; RS "
                    "+0.0340, seed spread (sum of stds) 0.0085 over 2/2 "
                    "seeds: above by more than the spread"),
            std::string::npos)
      << md;
  // Square: one good seed and one that never turned: +0.005 within 0.0212.
  EXPECT_NE(md.find("RS +0.0050, seed spread (sum of stds) 0.0212 over 2/2 "
                    "seeds: not separated"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("RS +0.0450, seed spread (sum of stds) 0.0000 over 1/1 "
                    "seeds: one seed on a side: no spread measured"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace t2m
