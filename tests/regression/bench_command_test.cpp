// crater bench on a small bed: every size and thread count gets a row of positive figures,
// the bed is cut and tiled to the sizes asked, --pin binds the threads to the CPUs in order and
// changes no state, and --features shows the frictionless lists keeping 8 bytes a pair less
// (no tangential history). Speeds are not asserted: they are benchmarks (bench/RESULTS.md),
// not tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

#include "bench/thread_pinning.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

struct Row {
  std::vector<std::string> words;
  double number(std::size_t k) const { return std::stod(words.at(k)); }
};

// The output's table rows: lines whose first word is a number (sizes mode) or a case name
// followed by numbers (features mode).
std::vector<Row> rowsOf(const std::string& output, bool named) {
  std::vector<Row> rows;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    Row row;
    for (std::string w; words >> w;) row.words.push_back(w);
    if (row.words.size() < 4) continue;
    const std::string& probe = row.words[named ? row.words.size() - 1 : 0];
    if (probe.find_first_not_of("0123456789.e+-") == std::string::npos && std::isdigit(static_cast<unsigned char>(probe[0]))) {
      rows.push_back(row);
    }
  }
  return rows;
}

// The table is read from stdout alone: progress lines (the bed's settling, which a slow build
// such as the sanitizer one takes long enough to report) go to stderr and can end in a number.
std::string benchCommand(const std::filesystem::path& dir, const std::string& args) {
  const std::filesystem::path progress = dir / "bench-stderr.txt";
  const std::string command = "cd '" + dir.string() + "' && CRATER_CACHE_DIR='" + (dir / "cache").string() +
                              "' OMP_WAIT_POLICY=passive '" + CRATER_BINARY + "' bench small.yaml " + args +
                              " 2>'" + progress.string() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[512];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  EXPECT_EQ(status, 0) << out << test::readFile(progress);
  return out;
}

const char* kSmallScene = R"(name: small-bench
domain: {width: 0.03, height: 0.1}
bed: {count: 300, size: {kind: mono, diameter: 1.5e-3}, seed: 2}
projectile: {diameter: 6.0e-3, velocity: [0, -10]}
time: {end: 0.01}
)";

TEST(BenchCommand, PrintsARowPerSizeAndThreadCount) {
  const auto dir = test::freshDirectory("bench-sizes");
  test::writeFile(dir / "small.yaml", kSmallScene);
  const std::string out = benchCommand(dir, "--sizes 150,600 --threads 1,2 --steps 30 --rounds 2");
  const std::vector<Row> rows = rowsOf(out, false);
  ASSERT_EQ(rows.size(), 4u) << out;
  EXPECT_NE(out.find("best of 2 round(s)"), std::string::npos) << out;
  for (const Row& row : rows) {
    EXPECT_GT(row.number(2), 0.0) << "particle-steps/s";
    EXPECT_GT(row.number(5), 1.0) << "neighbour pairs per particle";
  }
  // The cut bed holds about half the grains, the tiled one about twice (plus the projectile).
  EXPECT_LT(rows[0].number(0), 200);
  EXPECT_GT(rows[0].number(0), 100);
  EXPECT_GT(rows[2].number(0), 550);
  EXPECT_EQ(rows[0].number(1), 1);
  EXPECT_EQ(rows[1].number(1), 2);
  EXPECT_EQ(rows[0].number(0), rows[1].number(0)) << "both thread counts step the same bodies";

  // The scaling lines agree with the table: the spread of one thread's costs over the two
  // sizes, and each size's speed-up of two threads over one.
  double lo = 0, hi = 0, spread = 0, middle = 0;
  const std::size_t at = out.find("cost per particle-step, 1 thread(s):");
  ASSERT_NE(at, std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + at, "cost per particle-step, 1 thread(s): %lf to %lf ns, +-%lf %% of the middle (%lf",
                        &lo, &hi, &spread, &middle), 4) << out.substr(at);
  const double ns_small = rows[0].number(3), ns_large = rows[2].number(3);
  EXPECT_NEAR(lo, std::min(ns_small, ns_large), 0.006);
  EXPECT_NEAR(hi, std::max(ns_small, ns_large), 0.006);
  // The line's numbers are rounded (lo, hi and the middle within 0.005 ns, the spread within
  // 0.05 %), and lo and hi are read back rounded: 100 (hi - lo) / (hi + lo) moves by up to
  // 100 * 0.005 * (2 lo + 2 hi) / (hi + lo)^2 = 1 / (hi + lo) % through them, and the middle
  // by 0.005 ns. (A bound of 0.06 % on the spread failed 1 run in 20.)
  EXPECT_NEAR(spread, 100.0 * (hi - lo) / (hi + lo), 0.05 + 1.0 / (hi + lo) + 1e-9);
  EXPECT_NEAR(middle, 0.5 * (lo + hi), 0.005 + 0.005 + 1e-9);
  const std::size_t up = out.find("speed-up of 2 threads over 1:");
  ASSERT_NE(up, std::string::npos) << out;
  unsigned long n0 = 0, n1 = 0;
  double s0 = 0, s1 = 0;
  ASSERT_EQ(std::sscanf(out.c_str() + up, "speed-up of 2 threads over 1: %lu: %lfx, %lu: %lfx", &n0, &s0, &n1, &s1), 4)
      << out.substr(up);
  EXPECT_EQ(n0, static_cast<unsigned long>(rows[0].number(0)));
  EXPECT_EQ(n1, static_cast<unsigned long>(rows[2].number(0)));
  EXPECT_NEAR(s0, rows[1].number(2) / rows[0].number(2), 0.006 + 1e-3 * s0);
  EXPECT_NEAR(s1, rows[3].number(2) / rows[2].number(2), 0.006 + 1e-3 * s1);

  // Round by round: each size's median, then its two rounds' speed-ups (the median of two is
  // their mean).
  const std::string by_round = "speed-up of 2 threads over 1 round by round (median, then each round):";
  const std::size_t at_rounds = out.find(by_round);
  ASSERT_NE(at_rounds, std::string::npos) << out;
  unsigned long m0 = 0, m1 = 0;
  double med0 = 0, a0 = 0, b0 = 0, med1 = 0, a1 = 0, b1 = 0;
  ASSERT_EQ(std::sscanf(out.c_str() + at_rounds + by_round.size(), " %lu: %lfx (%lf, %lf), %lu: %lfx (%lf, %lf)",
                        &m0, &med0, &a0, &b0, &m1, &med1, &a1, &b1), 8)
      << out.substr(at_rounds);
  EXPECT_EQ(m0, n0);
  EXPECT_EQ(m1, n1);
  EXPECT_NEAR(med0, 0.5 * (a0 + b0), 0.011);
  EXPECT_NEAR(med1, 0.5 * (a1 + b1), 0.011);
  EXPECT_GT(a0, 0.0);
  EXPECT_GT(b1, 0.0);
}

// Two benches of the same cases, `rows` rows each: the same sizes and thread counts, positive
// speeds, and the same contacts and pairs per particle to the digits printed.
void expectSameCasesAndStates(const std::string& first, const std::string& second, std::size_t rows) {
  const std::vector<Row> a = rowsOf(first, false), b = rowsOf(second, false);
  ASSERT_EQ(a.size(), rows) << first;
  ASSERT_EQ(b.size(), rows) << second;
  for (std::size_t r = 0; r < rows; ++r) {
    EXPECT_EQ(b[r].number(0), a[r].number(0)) << "particles";
    EXPECT_EQ(b[r].number(1), a[r].number(1)) << "threads";
    EXPECT_GT(b[r].number(2), 0.0) << "particle-steps/s";
    EXPECT_EQ(b[r].words[4], a[r].words[4]) << "contacts per particle";
    EXPECT_EQ(b[r].words[5], a[r].words[5]) << "pairs per particle";
  }
}

TEST(BenchCommand, InterleavedThreadCountsStepTheSameStatesAsCasesInTurn) {
  // Slices of 7 steps that do not divide the 30 timed ones: each world must still run
  // exactly 230 steps, and end where the same case run on its own ends (the same contacts
  // and pairs, to the last pair: the threads and the slicing change no bit of a run).
  const auto dir = test::freshDirectory("bench-interleave");
  test::writeFile(dir / "small.yaml", kSmallScene);
  const std::string in_turn = benchCommand(dir, "--sizes 600 --threads 1,2 --steps 30");
  const std::string side_by_side = benchCommand(dir, "--sizes 600 --threads 1,2 --steps 30 --interleave 7");
  EXPECT_NE(side_by_side.find("thread counts interleaved 7 steps at a time"), std::string::npos) << side_by_side;
  EXPECT_EQ(in_turn.find("interleaved"), std::string::npos) << in_turn;
  expectSameCasesAndStates(in_turn, side_by_side, 2);
}

TEST(BenchCommand, PinnedThreadsRunOnTheAllowedCpusInOrderAndStepTheSameStates) {
  const auto dir = test::freshDirectory("bench-pin");
  test::writeFile(dir / "small.yaml", kSmallScene);
  const std::string free = benchCommand(dir, "--sizes 600 --threads 1,2 --steps 30");
  const std::string pinned = benchCommand(dir, "--sizes 600 --threads 1,2 --steps 30 --pin");
  EXPECT_EQ(free.find("pinned"), std::string::npos) << free;
  // The bench inherits this test's CPUs: thread t goes to the t-th of them (modulo their count).
  const std::vector<int> cpus = allowedCpus();
  if (!cpus.empty()) {
    const std::string expected = "threads pinned: thread 0 on CPU " + std::to_string(cpus[0]) +
                                 ", thread 1 on CPU " + std::to_string(cpus[1 % cpus.size()]) + "\n";
    EXPECT_NE(pinned.find(expected), std::string::npos) << expected << pinned;
    const std::string features = benchCommand(dir, "--features --steps 30 --pin");
    EXPECT_NE(features.find(expected), std::string::npos) << expected << features;
  }
  expectSameCasesAndStates(free, pinned, 2);
}

TEST(BenchCommand, FeaturesShowTheFrictionlessListsKeepNoHistory) {
  const auto dir = test::freshDirectory("bench-features");
  test::writeFile(dir / "small.yaml", kSmallScene);
  const std::string out = benchCommand(dir, "--features --steps 30 --rounds 2");
  const std::vector<Row> rows = rowsOf(out, true);
  ASSERT_EQ(rows.size(), 4u) << out;
  EXPECT_EQ(rows[0].words[0], "as");
  EXPECT_EQ(rows[1].words[0], "frictionless");
  EXPECT_EQ(rows[2].words[0] + " " + rows[2].words[1], "one material");
  EXPECT_EQ(rows[3].words[0] + " " + rows[3].words[1], "two materials");
  // The material cases step the same bed with friction: the same history bytes and contacts.
  for (std::size_t k : {2u, 3u}) {
    EXPECT_EQ(rows[k].number(4), rows[0].number(4)) << out;
    EXPECT_EQ(rows[k].number(5), rows[0].number(5)) << out;
  }
  // case, particle-steps/s, ns/p-step, B/pair, contacts/p, speed-up ("as given" is 2 words)
  const double with_history = rows[0].number(4), without = rows[1].number(3);
  EXPECT_NEAR(with_history - without, 8.0, 1e-9) << out;
  EXPECT_EQ(rows[0].number(6), 1.0) << "the first case is the reference of the ratios";
  EXPECT_GT(rows[1].number(5), 0.0);
}

}  // namespace
}  // namespace crater
