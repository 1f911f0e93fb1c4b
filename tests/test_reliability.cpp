// Reliability on adversarial input (issue 17): one group of tests per defect class. Each
// feeds the input that broke millsim before and asserts how it is answered now.
#include "cli_support.hpp"
#include "core/binary_io.hpp"
#include "core/engine.hpp"
#include "core/liner.hpp"
#include "core/outline_check.hpp"
#include "io/atomic_file.hpp"
#include "output/output_lock.hpp"
#include "output/summary.hpp"
#include "run/checkpoint.hpp"
#include "scene/liner_profile.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"
#include "study/case_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <csignal>
#include <sys/resource.h>
#include <sys/stat.h>

namespace {

namespace fs = std::filesystem;
using millsim::test::fresh_test_dir;
using millsim::test::read_text;
using millsim::test::run_millsim;
using millsim::test::small_mill_scene;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// 1. Nothing that validation accepts may throw later; no exception escapes a worker thread.

TEST(ReliabilityCrash, ARevolutionTooShortForTheRunProtocolIsRefusedByCheck) {
  const auto r = run_millsim("check " + small_mill_scene +
                             " --set run.time_step=0.05 --set mill.critical_speed_fraction=3");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "mill.critical_speed_fraction")) << r.output;
  EXPECT_TRUE(contains(r.output, "the run protocol needs at least 8")) << r.output;
}

TEST(ReliabilityCrash, AVanishingSpeedIsRefusedByCheckNotRun) {
  const auto r =
      run_millsim("check " + small_mill_scene + " --set mill.critical_speed_fraction=5e-324");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "MILLSIM_MAX_PARTICLE_STEPS")) << r.output;
}

TEST(ReliabilityCrash, ASweepCaseThatCannotRunIsRefusedBeforeAnyCaseRuns) {
  const fs::path dir = fresh_test_dir("rel_sweep_crash");
  write(dir / "study.toml", "base = \"" + small_mill_scene +
                                "\"\n[[axis]]\nkey = \"mill.critical_speed_fraction\"\n"
                                "values = [0.6, 5e-324]\n");
  const auto r =
      run_millsim("sweep " + (dir / "study.toml").string() + " --output " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(ReliabilityCrash, AnExceptionInAWorkerLeavesItsThreadAndTheOtherItemsFinish) {
  std::vector<int> done;
  EXPECT_THROW(millsim::CasePool<int>::run(
                   2, 6,
                   [](size_t k) -> int {
                     if (k == 2) throw std::runtime_error("case 3 fails");
                     return static_cast<int>(k);
                   },
                   [&](size_t, int&& v) { done.push_back(v); }, {}, 5),
               std::runtime_error);
  std::sort(done.begin(), done.end());
  EXPECT_EQ(done, (std::vector<int>{0, 1, 3, 4, 5}));
}

// 2. Every geometric quantity derived from input is finite and checked; NaN fails every check.

// A square outline inside a shell of radius 0.5 m, corners at 0.45 m, one piece an arc.
std::string square_profile(const std::string& arc_radius) {
  const double c = 0.45 / std::numbers::sqrt2;
  return "x,y,radius,surface\n" + std::to_string(c) + "," + std::to_string(-c) + "," + arc_radius +
         ",shell\n" + std::to_string(c) + "," + std::to_string(c) + ",0,lifter\n" +
         std::to_string(-c) + "," + std::to_string(c) + ",0,shell\n" + std::to_string(-c) + "," +
         std::to_string(-c) + ",0,shell\n";
}

std::string profile_error(const std::string& text) {
  const fs::path file = fresh_test_dir("rel_profile") / "liner.csv";
  write(file, text);
  try {
    millsim::read_liner_profile(file, 0.5);
  } catch (const millsim::SceneError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ReliabilityGeometry, HugeArcRadiiAreRefusedNotTurnedIntoNaNCentres) {
  EXPECT_EQ(profile_error(square_profile("0")), "accepted");
  EXPECT_EQ(profile_error(square_profile("1")), "accepted"); // a bulge of radius 1 m
  for (const char* r : {"1e160", "1e200", "1e308", "-1e250"}) {
    const std::string e = profile_error(square_profile(r));
    EXPECT_TRUE(contains(e, "liner.csv:2")) << r << ": " << e;
    EXPECT_TRUE(contains(e, "shell radii")) << r << ": " << e;
  }
}

TEST(ReliabilityGeometry, ANonFiniteOutlineNeverPassesTheLinerOrCrossingChecks) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double c = 0.3;
  std::vector<millsim_primitive> square = {
      {MILLSIM_SEGMENT, MILLSIM_SURFACE_SHELL, c, -c, c, c, 0, 0},
      {MILLSIM_SEGMENT, MILLSIM_SURFACE_SHELL, c, c, -c, c, 0, 0},
      {MILLSIM_SEGMENT, MILLSIM_SURFACE_SHELL, -c, c, -c, -c, 0, 0},
      {MILLSIM_SEGMENT, MILLSIM_SURFACE_SHELL, -c, -c, c, -c, 0, 0}};
  EXPECT_FALSE(millsim::first_crossing(square, 1e-9));
  EXPECT_NO_THROW(millsim::Liner(square, 0.01));
  auto arc = square;
  arc[0] = {MILLSIM_ARC_CW, MILLSIM_SURFACE_SHELL, c, -c, c, c, nan, nan};
  EXPECT_TRUE(millsim::first_crossing(arc, 1e-9));
  EXPECT_THROW(millsim::Liner(arc, 0.01), std::invalid_argument);
  auto point = square;
  point[2].x1 = point[3].x0 = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(millsim::first_crossing(point, 1e-9));
  EXPECT_THROW(millsim::Liner(point, 0.01), std::invalid_argument);
}

// 3. Checkpoints: a checksum, every count bounded by the bytes left, plausible contents.

struct CheckpointFixture {
  millsim::SceneSpec scene = millsim::load_scene(small_mill_scene, {});
  millsim::MillModel model = millsim::build_mill(scene);
  millsim::Engine engine{model.setup};
  millsim::RunState state;
  CheckpointFixture() {
    for (int k = 0; k < 300; ++k)
      engine.step();
  }
  std::string decode_error(const std::string& bytes) {
    millsim::Engine fresh(model.setup);
    millsim::RunState s;
    try {
      millsim::decode_checkpoint(bytes, "scene", fresh, s);
    } catch (const millsim::CheckpointError& e) {
      return e.what();
    }
    return "accepted";
  }
};

TEST(ReliabilityCheckpoint, AnyChangedByteOrCutIsRefusedByTheChecksum) {
  CheckpointFixture f;
  const std::string good = millsim::encode_checkpoint(f.engine, f.state, "scene", 1.0);
  EXPECT_EQ(f.decode_error(good), "accepted");
  int refused = 0, tried = 0;
  for (size_t at = 40; at < good.size(); at += good.size() / 97, ++tried) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    const std::string e = f.decode_error(bad);
    refused += e != "accepted";
    EXPECT_TRUE(contains(e, "checksum")) << "byte " << at << ": " << e;
  }
  EXPECT_EQ(refused, tried);
  EXPECT_NE(f.decode_error(good.substr(0, good.size() / 2)), "accepted");
}

TEST(ReliabilityCheckpoint, AnOlderFormatIsRefusedWithItsNumber) {
  CheckpointFixture f;
  millsim::BinaryWriter old;
  old.put_string("millsim checkpoint");
  old.put(uint32_t{2});
  old.put_string("whatever follows");
  const std::string e = f.decode_error(old.bytes());
  EXPECT_TRUE(contains(e, "format 2")) << e;
  EXPECT_TRUE(contains(e, "rerun without --resume")) << e;
}

TEST(ReliabilityCheckpoint, ACountBeyondTheBytesLeftIsRefusedBeforeAllocating) {
  millsim::BinaryWriter w;
  w.put(uint64_t{1} << 60); // 2^60 doubles
  w.put(1.0);
  millsim::BinaryReader in(w.bytes());
  EXPECT_THROW(in.get_vector<double>(), std::runtime_error);
  millsim::BinaryReader in2(w.bytes());
  EXPECT_THROW(in2.get_array(), std::runtime_error);
  millsim::BinaryReader in3(w.bytes());
  EXPECT_THROW(in3.get_string(), std::runtime_error);
}

TEST(ReliabilityCheckpoint, ImplausibleContentsUnderAValidChecksumAreRefused) {
  CheckpointFixture f;
  // Revolution records out of order, or after the engine's time.
  auto with_record = [&](int index, double t_begin, double t_end) {
    millsim::RunState s;
    millsim::RevolutionRecord r{};
    r.index = index;
    r.t_begin = t_begin;
    r.t_end = t_end;
    s.revolutions.push_back(r);
    s.revolution_start_time = s.part_start_time = t_end;
    return millsim::encode_checkpoint(f.engine, s, "scene", 1.0);
  };
  const double now = f.engine.time();
  EXPECT_EQ(f.decode_error(with_record(1, 0.0, 0.5 * now)), "accepted");
  EXPECT_TRUE(contains(f.decode_error(with_record(2, 0.0, 0.5 * now)), "revolution 1"));
  EXPECT_TRUE(contains(f.decode_error(with_record(1, 0.0, 2.0 * now)), "revolution 1"));
  EXPECT_TRUE(contains(f.decode_error(with_record(1, 0.0, std::nan(""))), "revolution 1"));
  // A ball outside the mill.
  millsim::EngineSetup outside = f.model.setup;
  outside.balls.x[0] = 10.0;
  millsim::Engine moved(outside);
  const std::string e = f.decode_error(millsim::encode_checkpoint(moved, f.state, "scene", 1.0));
  EXPECT_TRUE(contains(e, "left the mill")) << e;
  // A negative wall time.
  EXPECT_TRUE(contains(f.decode_error(millsim::encode_checkpoint(f.engine, f.state, "scene", -1.0)),
                       "wall time"));
}

// 4. Memory is estimated before it is allocated and refused beyond a documented limit.

TEST(ReliabilityMemory, AHugeChargeIsRefusedByCheckWithTheFigure) {
  const auto r = run_millsim("check " + small_mill_scene +
                             " --set mill.diameter=100 --set 'charge.sizes=[[0.01, 1.0]]'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "charge.sizes")) << r.output;
  EXPECT_TRUE(contains(r.output, "e+10 bytes")) << r.output; // 2.9e7 balls at 1 kB
  EXPECT_TRUE(contains(r.output, "MILLSIM_MAX_MEMORY")) << r.output;
}

TEST(ReliabilityMemory, TinyObserverCellsAndBinsAreRefused) {
  for (const char* set : {"output.charge_profile=true --set output.profile_cell=1e-9",
                          "output.wear_map=true --set output.wear_bin_length=1e-9"}) {
    const auto r = run_millsim("check " + small_mill_scene + " --set " + set);
    EXPECT_EQ(r.code, 2) << set << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "MILLSIM_MAX_MEMORY")) << r.output;
  }
}

TEST(ReliabilityMemory, AHugeStudyIsRefusedBeforeItsCasesAreBuilt) {
  const fs::path dir = fresh_test_dir("rel_huge_study");
  write(dir / "range.toml", "base = \"" + small_mill_scene +
                                "\"\n[[axis]]\nkey = \"charge.filling\"\n"
                                "range = { from = 0.2, to = 0.4, steps = 1000000000 }\n");
  write(dir / "grid.toml",
        "base = \"" + small_mill_scene + "\"\nseeds = 1000\n" +
            "[[axis]]\nkey = \"charge.filling\"\nrange = { from = 0.2, to = 0.4, "
            "steps = 1000 }\n[[axis]]\nkey = \"mill.length\"\nrange = { from = 0.2, "
            "to = 0.4, steps = 1000 }\n");
  for (const char* study : {"range.toml", "grid.toml"}) {
    const auto r =
        run_millsim("sweep " + (dir / study).string() + " --output " + (dir / "out").string());
    EXPECT_EQ(r.code, 2) << study << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "MILLSIM_MAX_MEMORY")) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

TEST(ReliabilityMemory, InputFilesAreReadWithABoundAndOnlyWhenRegular) {
  const fs::path dir = fresh_test_dir("rel_inputs");
  fs::create_directories(dir / "a_directory");
  ASSERT_EQ(mkfifo((dir / "fifo.toml").c_str(), 0600), 0);
  // A FIFO would block the reader forever; a device never ends; a directory is not a scene.
  for (const std::string& scene :
       {(dir / "fifo.toml").string(), std::string("/dev/zero"), (dir / "a_directory").string()}) {
    const auto r = run_millsim("check " + scene);
    EXPECT_EQ(r.code, 2) << scene << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "not a regular file")) << r.output;
  }
  for (const std::string& liner : {std::string("/dev/zero"), (dir / "a_directory").string()}) {
    const auto r = run_millsim("check " + small_mill_scene +
                               " --set liner.geometry=profile --set liner.file=" + liner);
    EXPECT_EQ(r.code, 2) << liner << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "liner.file")) << r.output;
    EXPECT_TRUE(contains(r.output, "not a regular file")) << r.output;
  }
  const auto big = run_millsim("check " + small_mill_scene + " 2>&1; MILLSIM_MAX_INPUT_BYTES=100 " +
                               MILLSIM_CLI + " check " + small_mill_scene);
  EXPECT_EQ(big.code, 2) << big.output;
  EXPECT_TRUE(contains(big.output, "more than the limit of 100")) << big.output;
}

// 5. Two runs into one output directory: the second refuses.

TEST(ReliabilityLock, ASecondWriterOfAnOutputDirectoryIsRefused) {
  const fs::path dir = fresh_test_dir("rel_lock");
  {
    const millsim::OutputLock first(dir);
    EXPECT_THROW(millsim::OutputLock second(dir), millsim::SceneError);
    const auto r = run_millsim("run " + small_mill_scene + " --output " + dir.string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "another millsim is writing into this directory")) << r.output;
    EXPECT_FALSE(fs::exists(dir / "power.csv"));
  }
  EXPECT_NO_THROW(millsim::OutputLock again(dir)); // released with its holder
}

// 12. A failed write says why and leaves no temporary file.

TEST(ReliabilityLeftovers, AFailedAtomicWriteNamesTheReasonAndRemovesItsTemporaryFile) {
  const fs::path dir = fresh_test_dir("rel_atomic");
  fs::create_directories(dir);
  try {
    millsim::write_file_atomically(dir / "missing" / "x.csv", "data");
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "No such file or directory")) << e.what();
  }
  // A full disk, as the file size limit: writes past 1000 bytes fail with EFBIG.
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 1000;
  setrlimit(RLIMIT_FSIZE, &small);
  std::string error;
  try {
    millsim::write_file_atomically(dir / "big.csv", std::string(100000, 'x'));
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(contains(error, "File too large")) << error;
  EXPECT_FALSE(fs::exists(dir / "big.csv.tmp"));
  EXPECT_FALSE(fs::exists(dir / "big.csv"));
}

// 6. No non-finite number is ever written as a result.

TEST(ReliabilityNonFinite, ExtremeSizesAreRefusedAndASummaryNeverHoldsInfinity) {
  for (const char* set : {"mill.length=1e308", "mill.diameter=1e308", "charge.density=1e308"}) {
    const auto r = run_millsim("check " + small_mill_scene + " --set " + set);
    EXPECT_EQ(r.code, 2) << set << ": " << r.output;
    const std::string key = std::string(set).substr(0, std::string(set).find('='));
    EXPECT_TRUE(contains(r.output, "--set " + key + ": value 1e+308 is out of range")) << r.output;
  }
  toml::table summary{{"power_kw", std::numeric_limits<double>::infinity()}};
  EXPECT_THROW(millsim::summary_json(summary), millsim::InstabilityError);
  toml::table nested{{"observers", toml::table{{"x", toml::array{1.0, std::nan("")}}}}};
  EXPECT_THROW(millsim::summary_json(nested), millsim::InstabilityError);
}

// 7 and 10. Command-line numbers are finite; every command-line error exits 2, every blow-up 3.

TEST(ReliabilityExitCodes, CommandLineErrorsExitTwoWithAClearMessage) {
  const fs::path dir = fresh_test_dir("rel_exit");
  const std::string s = small_mill_scene;
  const struct {
    std::string args, message;
  } cases[] = {
      {"frobnicate", "unknown command 'frobnicate'"},
      {"run --no-such-option", "no-such-option"},
      {"run " + s + " --checkpoint-every 0", "not in range 1 to 1000000"},
      {"run " + s + " --snapshot-every nan", "not a finite number"},
      {"calibrate power " + s + " --measured-kw nan --parameter contact.friction --bounds 0,1",
       "'nan' is not a finite number"},
      {"calibrate power " + s + " --measured-kw 1 --parameter contact.friction --bounds 0,inf",
       "not a finite number"},
      {"calibrate contact " + s + " --impact-velocity nan", "not a finite number"},
      {"convergence " + s + " --dt-factors 1,nan", "not a finite number"},
      {"run " + s + " --output /dev/null/out", "cannot create the output directory"},
      {"check " + s + " --set run.seed=1 --set run.seed=2", "given twice"},
      {"check " + s + " --set run.seed=" + std::string(400, '9'), "not a number TOML can hold"},
      {"check " + s + " --set \"$(printf 'liner.geometry=\\377\\376')\"", "valid UTF-8"},
      {"check " + s + " --set mill.diameter=1e308", "mill.diameter"},
      {"run " + s + " --snapshot-every 1e-300 --output " + (dir / "frames").string(),
       "MILLSIM_MAX_FRAMES"},
      {"check " + s + " --set output.vtk_every=1e-9", "MILLSIM_MAX_FRAMES"},
      {"convergence " + s + " --dt-factors 1,1e-300 --output " + (dir / "conv").string(),
       "MILLSIM_MAX_PARTICLE_STEPS"},
  };
  for (const auto& c : cases) {
    const auto r = run_millsim(c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.output;
    EXPECT_TRUE(contains(r.output, c.message)) << c.args << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_FALSE(fs::exists(dir / "conv"));
  EXPECT_EQ(run_millsim("--help").code, 0);
}

TEST(ReliabilityExitCodes, ANonFiniteForceExitsThreeFromEveryCommand) {
  const fs::path dir = fresh_test_dir("rel_blow_up");
  const std::string env = std::string("MILLSIM_PLUGIN_PATH=") + MILLSIM_BROKEN_PLUGIN_DIR +
                          "/nan_forces " + MILLSIM_CLI;
  const std::string scene = " " + small_mill_scene + " --set contact.law=nan_forces --output ";
  for (const char* command : {"run", "calibrate contact", "convergence"}) {
    const auto r = run_millsim("--help >/dev/null; " + env + " " + std::string(command) + scene +
                               (dir / "out").string());
    EXPECT_EQ(r.code, 3) << command << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "numerical blow-up")) << command << ": " << r.output;
  }
}

// 11. Plugins: a file that is no plugin is refused without being loaded; scene plugin paths
// can be forbidden; missing directories and directories named like plugins are visible.

TEST(ReliabilityPlugins, ScenePluginPathsAreCheckedAndCanBeForbidden) {
  const fs::path dir = fresh_test_dir("rel_plugins");
  fs::create_directories(dir / "plugins" / "linear_spring_dashpot.so"); // a directory
  std::string scene = read_text(small_mill_scene);
  write(dir / "with_paths.toml", "[plugins]\npaths = [\"plugins\"]\n" + scene);
  write(dir / "missing_path.toml", "[plugins]\npaths = [\"nowhere\"]\n" + scene);
  const auto named_dir = run_millsim("check " + (dir / "with_paths.toml").string());
  EXPECT_EQ(named_dir.code, 2) << named_dir.output;
  EXPECT_TRUE(contains(named_dir.output, "is not a regular file")) << named_dir.output;
  const auto missing = run_millsim("check " + (dir / "missing_path.toml").string());
  EXPECT_EQ(missing.code, 0) << missing.output;
  EXPECT_TRUE(contains(missing.output, "warning")) << missing.output;
  EXPECT_TRUE(contains(missing.output, "nowhere does not exist")) << missing.output;
  const auto forbidden = run_millsim("check " + (dir / "with_paths.toml").string() +
                                     " 2>&1; MILLSIM_NO_SCENE_PLUGINS=1 " + MILLSIM_CLI +
                                     " check " + (dir / "with_paths.toml").string());
  EXPECT_EQ(forbidden.code, 2) << forbidden.output;
  EXPECT_TRUE(contains(forbidden.output, "MILLSIM_NO_SCENE_PLUGINS")) << forbidden.output;
  const auto listed =
      run_millsim("plugins 2>&1; MILLSIM_PLUGIN_PATH=" + (dir / "nowhere").string() + " " +
                  MILLSIM_CLI + " plugins");
  EXPECT_TRUE(contains(listed.output, "nowhere: on the plugin search path but not a directory"))
      << listed.output;
}

TEST(ReliabilityPlugins, ALibraryWithoutAManifestIsRefusedBeforeItsCodeRuns) {
  // A shared library whose constructor would leave a mark: it must never be loaded.
  const fs::path dir = fresh_test_dir("rel_not_a_plugin");
  write(dir / "src.cpp", "#include <fstream>\n__attribute__((constructor)) static void mark() "
                         "{ std::ofstream(\"" +
                             (dir / "ran").string() + "\") << 1; }\n");
  fs::create_directories(dir / "plugins");
  const std::string compile = "c++ -shared -fPIC -o " + (dir / "plugins" / "sneaky.so").string() +
                              " " + (dir / "src.cpp").string();
  ASSERT_EQ(std::system(compile.c_str()), 0);
  write(dir / "scene.toml",
        "[plugins]\npaths = [\"plugins\"]\n" +
            read_text(small_mill_scene)
                .replace(read_text(small_mill_scene).find("rectangular_lifters"), 19, "sneaky"));
  const auto r = run_millsim("check " + (dir / "scene.toml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "read without loading it")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "ran")) << "the library's constructor ran";
}

// 12. A lost or truncated case summary is written again on a rerun of the sweep.

TEST(ReliabilityLeftovers, ARerunRepairsALostOrTruncatedCaseSummary) {
  const fs::path dir = fresh_test_dir("rel_repair");
  write(dir / "study.toml", "base = \"" + small_mill_scene +
                                "\"\n[[axis]]\nkey = \"charge.filling\"\nvalues = [0.3, 0.35]\n");
  const std::string sweep = "sweep " + (dir / "study.toml").string() + " --output " +
                            (dir / "out").string() + " --jobs 2";
  ASSERT_EQ(run_millsim(sweep).code, 0);
  std::vector<fs::path> summaries;
  for (const auto& e : fs::directory_iterator(dir / "out" / "cases"))
    summaries.push_back(e.path() / "summary.json");
  ASSERT_EQ(summaries.size(), 2u);
  const std::string first = read_text(summaries[0]), second = read_text(summaries[1]);
  fs::remove(summaries[0]);
  fs::resize_file(summaries[1], second.size() / 2);
  const auto rerun = run_millsim(sweep);
  EXPECT_EQ(rerun.code, 0) << rerun.output;
  EXPECT_EQ(read_text(summaries[0]), first);
  EXPECT_EQ(read_text(summaries[1]), second);
}

// 8. (outline check) The sweep finds the same first crossing as testing every pair.

bool segments_meet(const millsim_primitive& p, const millsim_primitive& q) {
  auto orient = [](double ax, double ay, double bx, double by, double cx, double cy) {
    const double v = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    return (v > 0) - (v < 0);
  };
  const int o1 = orient(p.x0, p.y0, p.x1, p.y1, q.x0, q.y0);
  const int o2 = orient(p.x0, p.y0, p.x1, p.y1, q.x1, q.y1);
  const int o3 = orient(q.x0, q.y0, q.x1, q.y1, p.x0, p.y0);
  const int o4 = orient(q.x0, q.y0, q.x1, q.y1, p.x1, p.y1);
  return o1 != o2 && o3 != o4; // general position: no three points on a line
}

TEST(ReliabilityOutlineCheck, TheSweepFindsTheFirstCrossingPairOfABruteForceSearch) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  int crossing_outlines = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // A star-shaped polygon round the axis with random radii and angular jitter: some cross.
    const int n = 5 + trial % 40;
    std::vector<double> x(n), y(n);
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * (k + 0.9 * jitter(rng)) / n;
      const double r = 0.3 + 0.15 * jitter(rng);
      x[k] = r * std::cos(a);
      y[k] = r * std::sin(a);
    }
    std::vector<millsim_primitive> outline;
    for (int k = 0; k < n; ++k)
      outline.push_back({MILLSIM_SEGMENT, MILLSIM_SURFACE_SHELL, x[k], y[k], x[(k + 1) % n],
                         y[(k + 1) % n], 0, 0});
    std::optional<std::pair<int, int>> brute;
    for (int i = 0; i < n && !brute; ++i)
      for (int j = i + 2; j < n && !brute; ++j)
        if (!(i == 0 && j == n - 1) && segments_meet(outline[i], outline[j])) brute = {i, j};
    crossing_outlines += brute.has_value();
    EXPECT_EQ(millsim::first_crossing(outline, 1e-12), brute) << "trial " << trial;
  }
  EXPECT_GT(crossing_outlines, 30);
  EXPECT_LT(crossing_outlines, 290);
}

TEST(ReliabilityOutlineCheck, AFortyThousandPieceOutlineIsChecked) {
  // The 40 000 rows took 33 s with the pairwise test; the sweep tests a few pairs per
  // piece. A dented circle with one crossing placed among the last pieces.
  const int n = 40000;
  std::vector<millsim_primitive> outline;
  for (int k = 0; k < n; ++k) {
    const double a0 = 2.0 * std::numbers::pi * k / n, a1 = 2.0 * std::numbers::pi * (k + 1) / n;
    const double r0 = 0.4 + 0.001 * (k % 2), r1 = 0.4 + 0.001 * ((k + 1) % 2);
    outline.push_back({MILLSIM_SEGMENT, MILLSIM_SURFACE_SHELL, r0 * std::cos(a0), r0 * std::sin(a0),
                       r1 * std::cos(a1), r1 * std::sin(a1), 0, 0});
  }
  EXPECT_FALSE(millsim::first_crossing(outline, 1e-12));
  // Piece n - 10 now runs through the axis and out across the ring on the far side.
  outline[n - 10].x1 = -1.1 * outline[n - 10].x0;
  outline[n - 10].y1 = -1.1 * outline[n - 10].y0;
  const auto crossing = millsim::first_crossing(outline, 1e-12);
  ASSERT_TRUE(crossing);
  EXPECT_EQ(crossing->second, n - 10);
}

// 9. Every run-time refusal is also a check refusal.

TEST(ReliabilityValidation, AnRpmBeyondThreeTimesCriticalIsRefusedLikeTheFraction) {
  const fs::path dir = fresh_test_dir("rel_rpm");
  std::string scene = read_text(small_mill_scene);
  scene.replace(scene.find("critical_speed_fraction = 0.6"), 29, "rpm = 1e6");
  write(dir / "scene.toml", scene);
  const auto c = run_millsim("check " + (dir / "scene.toml").string());
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_TRUE(contains(c.output, "mill.rpm")) << c.output;
  EXPECT_TRUE(contains(c.output, "out of range")) << c.output;
  const auto run =
      run_millsim("run " + (dir / "scene.toml").string() + " --output " + (dir / "out").string());
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << "no output directory for bad input";
}

TEST(ReliabilityValidation, APackingThatHoldsLessThanTwoBallsIsRefused) {
  const auto r = run_millsim("check " + small_mill_scene + " --set charge.packing_2d=1e-9");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "a charge needs at least two")) << r.output;
}

} // namespace
