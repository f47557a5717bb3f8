// `highways sweep`: in-process parallel runs, --emit-jobs run through GNU parallel, --merge; both give the same
// results; 1 and 2 jobs write the same results.csv apart from its timing columns; bad input exits 2 without writing
// anything.
#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>
#include <set>

#include "src/app/sweep_results.hpp"
#include "tests/app/cli_util.hpp"

namespace hw {
namespace fs = std::filesystem;
namespace {

const std::string kSweep = std::string(HIGHWAYS_SOURCE_DIR) + "/tests/app/sweep_data/tiny_sweep.yaml";

/// Columns that must not depend on where or how a run was executed (timings excluded).
const char* const kDeterministic[] = {"sweep.vehicles", "sweep.seed", "vehicles", "seed", "avg_speed",
                                      "missions_completed", "plans", "failed_plans", "sim_time_s"};

Table read_table(const fs::path& p) { return parse_csv(test::slurp(p)); }

bool is_png(const fs::path& p) { return test::slurp(p).rfind("\x89PNG", 0) == 0; }

}  // namespace

TEST(SweepCommand, InProcessAndEmittedJobsThroughGnuParallelAgree) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel not installed";
  const fs::path dir = test::temp_dir("sweep_parallel");
  const fs::path a = dir / "inproc", b = dir / "emitted", jobs = dir / "jobs.txt";

  const auto r1 = test::highways("sweep " + kSweep + " --out " + a.string() + " --jobs 2 --quiet");
  ASSERT_EQ(r1.code, 0) << r1.err;
  const auto r2 = test::highways("sweep " + kSweep + " --emit-jobs " + jobs.string() + " --out " + b.string());
  ASSERT_EQ(r2.code, 0) << r2.err;
  const std::string lines = test::slurp(jobs);
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 4);
  EXPECT_FALSE(fs::exists(b / "results.csv"));  // nothing run yet
  ASSERT_EQ(std::system(("parallel --will-cite --halt now,fail=1 --jobs 2 < " + jobs.string() + " >/dev/null").c_str()), 0);
  const auto r3 = test::highways("sweep --merge " + b.string());
  ASSERT_EQ(r3.code, 0) << r3.err;

  const Table ta = read_table(a / "results.csv"), tb = read_table(b / "results.csv");
  ASSERT_EQ(ta.rows.size(), 4u);
  ASSERT_EQ(tb.rows.size(), 4u);
  for (const char* col : kDeterministic) {
    const int ia = ta.column(col), ib = tb.column(col);
    ASSERT_GE(ia, 0) << col;
    ASSERT_GE(ib, 0) << col;
    for (std::size_t r = 0; r < 4; ++r) EXPECT_EQ(ta.rows[r][ia], tb.rows[r][ib]) << col << " row " << r;
  }
  // Something actually moved, and the four runs are different runs.
  const int sp = ta.column("avg_speed");
  std::set<std::string> speeds;
  for (const auto& row : ta.rows) speeds.insert(row[sp]);
  EXPECT_GT(speeds.size(), 1u);
  const Table sa = read_table(a / "summary.csv");
  EXPECT_EQ(sa.rows.size(), 2u);  // vehicles 4 and 8, averaged over two seeds
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(is_png(a / "avg_speed.png"));
    EXPECT_TRUE(is_png(b / "avg_speed.png"));
  }
  fs::remove_all(dir);
}

TEST(SweepCommand, ThreadCountDoesNotChangeResults) {
  const fs::path dir = test::temp_dir("sweep_threads");
  ASSERT_EQ(test::highways("sweep " + kSweep + " --out " + (dir / "one").string() + " --jobs 1 --quiet").code, 0);
  ASSERT_EQ(test::highways("sweep " + kSweep + " --out " + (dir / "two").string() + " --jobs 3 --quiet").code, 0);
  const Table t1 = read_table(dir / "one" / "results.csv"), t2 = read_table(dir / "two" / "results.csv");
  ASSERT_EQ(t1.rows.size(), t2.rows.size());
  for (const char* col : kDeterministic) {
    const int i1 = t1.column(col), i2 = t2.column(col);
    ASSERT_GE(i1, 0);
    for (std::size_t r = 0; r < t1.rows.size(); ++r) EXPECT_EQ(t1.rows[r][i1], t2.rows[r][i2]) << col;
  }
  fs::remove_all(dir);
}

// The columns of results.csv that measure the machine rather than the run (wall and CPU times).
const char* const kTimingColumns[] = {"cpu_per_sim_s",     "cpu_time_s",      "physics_engine_s", "plan_time_max_us",
                                      "plan_time_mean_us", "realtime_factor", "wall_time_s"};

TEST(SweepCommand, OneAndTwoJobsWriteTheSameResultsApartFromTimings) {
  // Every planner family's kind (A*, AHA, WHCA) on both backends, with random failures, a late hub and lost messages.
  const std::string sweep = std::string(HIGHWAYS_SOURCE_DIR) + "/tests/app/sweep_data/faulty_sweep.yaml";
  const fs::path dir = test::temp_dir("sweep_jobs");
  for (const char* jobs : {"1", "2"}) {
    const auto r = test::highways("sweep " + sweep + " --out " + (dir / jobs).string() + " --jobs " + jobs + " --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string text1 = test::slurp(dir / "1" / "results.csv"), text2 = test::slurp(dir / "2" / "results.csv");
  const Table t1 = parse_csv(text1), t2 = parse_csv(text2);
  ASSERT_EQ(t1.columns, t2.columns);
  ASSERT_EQ(t1.rows.size(), 12u);
  ASSERT_EQ(t2.rows.size(), 12u);
  std::set<std::string> timing(std::begin(kTimingColumns), std::end(kTimingColumns));
  for (const std::string& c : timing) EXPECT_GE(t1.column(c), 0) << "timing column " << c << " is gone: update the list";
  int compared = 0;
  for (std::size_t k = 0; k < t1.columns.size(); ++k) {
    if (timing.count(t1.columns[k])) continue;
    ++compared;
    for (std::size_t r = 0; r < t1.rows.size(); ++r)
      EXPECT_EQ(t1.rows[r][k], t2.rows[r][k]) << t1.columns[k] << " of run " << r + 1 << " differs";
  }
  EXPECT_GT(compared, 20);
  // The runs did something: faults were injected, missions completed, and the seeds gave different runs.
  std::set<std::string> missions;
  for (const auto& row : t1.rows) {
    EXPECT_NE(row[t1.column("faults_injected")], "0");
    missions.insert(row[t1.column("missions_completed")] + "/" + row[t1.column("avg_speed")]);
  }
  EXPECT_GT(missions.size(), 6u);
  fs::remove_all(dir);
}

TEST(SweepCommand, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = test::temp_dir("sweep_bad");
  test::write(dir / "bad.yaml", "base: " + std::string(HIGHWAYS_SOURCE_DIR) +
                                    "/tests/app/sweep_data/tiny.yaml\nsweep:\n  vehicles: [4, 9999]\n");
  const auto r = test::highways("sweep " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.yaml:3:3:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto m = test::highways("sweep --merge " + (dir / "nothing").string());
  EXPECT_EQ(m.code, 2);
  fs::remove_all(dir);
}

}  // namespace hw
