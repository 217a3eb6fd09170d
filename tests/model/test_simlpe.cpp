// siMLPe (docs/models.md §12) with its authors' released weights, against the independent PyTorch
// implementation of the spec (python/mocast_torch/simlpe.py through
// tests/reference/simlpe_reference.py) on real S5 windows: one network call and the rolled 25
// frames; the importer (both spellings of the block names give the same tensors, bad files are
// refused with the CLI's error contract, the provenance's sha256 is checked); the committed
// checkpoint; and `mocast eval --protocol hri256` against the reference's per-action table.
#include <gtest/gtest.h>

#include "base/sha256.h"
#include "model/simlpe_predictor.h"
#include "model/thread_budget.h"
#include "torch_test_util.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;
namespace fs = std::filesystem;

// The released file (docs/models.md §12): read in place from the shared folder.
std::string releasedWeights() {
  return (fs::path(sharedData()) / ".." / "models" / "simlpe" / "h36m_model_40000.pth").string();
}
constexpr const char* kReleasedSha256 =
    "b44c1668d9a6d9a40456acdc29cdf6383e804d907c775b3c3885b0f0262ad161";

// OUTDIR of `simlpe_reference.py fixtures`, made once per process.
const std::string& simlpeFixtures() {
  static const std::string dir = [] {
    std::string d = scratchDir("simlpe-reference");
    ProcessResult r =
        runProcess(std::string(kPython) + " " + shellQuote(referenceScript("simlpe_reference.py")) +
                   " fixtures " + shellQuote(releasedWeights()) + " " +
                   shellQuote(sharedData() + "/h36m") + " " + shellQuote(d));
    if (r.status != 0) ADD_FAILURE() << "simlpe_reference.py fixtures failed:\n" << r.err;
    return d;
  }();
  return dir;
}

ModelSpec simlpeSpec() {
  ModelSpec s;
  s.arch = Arch::Simlpe;
  EXPECT_TRUE(applyPreset(std::string(defaultPreset(Arch::Simlpe)), s));
  applyArchDefaults(s);
  return s;
}

SimlpeWeights releasedSimlpe() {
  auto dict = readStateDict(releasedWeights());
  EXPECT_TRUE(dict.ok()) << (dict.ok() ? "" : dict.error().format());
  if (!dict.ok()) return SimlpeWeights::zeros(simlpeSpec());
  auto w = simlpeWeightsFromStateDict(*dict, simlpeSpec(), releasedWeights());
  EXPECT_TRUE(w.ok()) << (w.ok() ? "" : w.error().format());
  return w.ok() ? std::move(*w) : SimlpeWeights::zeros(simlpeSpec());
}

// mocast against PyTorch: the largest difference relative to the largest reference value, and
// (printed) relative to the largest motion, the prediction minus the last observed frame.
double relativeDifference(const torch::Tensor& ours, const torch::Tensor& ref,
                          const torch::Tensor& observed, const char* what) {
  const double diff = maxAbsDiff(ours, ref), scale = maxAbs(ref);
  const torch::Tensor last = observed.select(1, observed.size(1) - 1).unsqueeze(1);
  const double motion = maxAbs(ref - last);
  std::printf(
      "[ measured ] siMLPe %s: max |mocast - PyTorch| = %.3g mm; %.2g of the largest position "
      "(%.0f mm), %.2g of the largest motion from the last observed frame (%.0f mm)\n",
      what, diff, diff / scale, scale, diff / motion, motion);
  EXPECT_GT(motion, 10.0);  // the forecasts really move away from the last frame
  return diff / scale;
}

TEST(SimlpeAgainstPyTorch, OneCallOnRealWindowsMatches) {
  auto io = readTensors(simlpeFixtures() + "/windows.pt");
  torch::Tensor observed = tensorNamed(io, "observed_mm").contiguous();  // [B, 50, 66]
  torch::Tensor ref = tensorNamed(io, "step_mm");                        // [B, 10, 66]
  ASSERT_EQ(observed.size(0), 22);  // the first window of each sub-action of the 11 actions
  SimlpeNet net(releasedSimlpe(), 10);
  SimlpeNet::Scratch scratch = net.makeScratch();
  torch::Tensor ours = torch::empty_like(ref);
  torch::Tensor metres = (observed / 1000.0).contiguous();
  for (int b = 0; b < observed.size(0); ++b) {
    net.step(metres[b].data_ptr<float>(), ours[b].data_ptr<float>(), 10, scratch);
  }
  EXPECT_LE(relativeDifference(ours * 1000.0, ref, observed, "one call (10 frames)"), 1e-5);
}

TEST(SimlpeAgainstPyTorch, RolledForecastOfTheImportedCheckpointMatches) {
  const std::string out = scratchDir("simlpe-import") + "/ckpt";
  auto r = runProcess(shellQuote(mocastBinary()) + " import-pytorch --arch simlpe " +
                      shellQuote(releasedWeights()) + " --out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  auto meta = readMeta(out);
  ASSERT_TRUE(meta.ok()) << meta.error().format();
  EXPECT_EQ(meta->name, "simlpe-h36m-3d-50-25-imported");
  EXPECT_EQ(meta->parameters, 137580);
  EXPECT_EQ(meta->spec.inputN, 50);
  EXPECT_EQ(meta->spec.outputN, 25);
  EXPECT_EQ(meta->source.value("sha256", ""), kReleasedSha256);
  auto predictor = loadSimlpePredictor(out, *meta);
  ASSERT_TRUE(predictor.ok()) << predictor.error().format();
  EXPECT_EQ((*predictor)->info().precision, Precision::Float32);

  auto io = readTensors(simlpeFixtures() + "/windows.pt");
  torch::Tensor observed = tensorNamed(io, "observed_mm").contiguous();
  torch::Tensor ref = tensorNamed(io, "rolled_mm");  // [B, 25, 66]
  for (int threads : {1, 2}) {  // windows shared out over a team give the same numbers
    SCOPED_TRACE(threads);
    useThreadsOnThisThread(threads);
    torch::Tensor ours = torch::empty_like(ref);
    (*predictor)
        ->predictNodes(observed.data_ptr<float>(), int(observed.size(0)), ours.data_ptr<float>());
    EXPECT_LE(relativeDifference(ours, ref, observed, "rolled 25 frames"), 1e-5);
    // The rolled forecast's first call is the one-call forecast.
    torch::Tensor step = tensorNamed(io, "step_mm");
    EXPECT_LE(maxAbsDiff(ours.slice(1, 0, 10), step) / maxAbs(step), 1e-5);
  }
  useThreadsOnThisThread(1);
}

TEST(SimlpeImport, BothSpellingsGiveIdenticalTensors) {
  const std::string root = scratchDir("simlpe-spellings");
  const std::pair<std::string, std::string> files[] = {
      {releasedWeights(), root + "/old"}, {simlpeFixtures() + "/new_spelling.pt", root + "/new"}};
  for (const auto& [file, out] : files) {
    auto r = runProcess(shellQuote(mocastBinary()) + " import-pytorch --arch simlpe " +
                        shellQuote(file) + " --preset h36m-3d-50-25 --out " + shellQuote(out));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  auto old = readTensors(root + "/old/weights.pt"), fresh = readTensors(root + "/new/weights.pt");
  ASSERT_EQ(old.size(), 196u);
  ASSERT_EQ(fresh.size(), 196u);
  for (const auto& [name, t] : old) {
    SCOPED_TRACE(name);
    EXPECT_EQ(name.rfind("motion_transformer", 0), std::string::npos);  // today's names only
    ASSERT_TRUE(fresh.count(name));
    EXPECT_EQ(t.shape, fresh.at(name).shape);
    EXPECT_EQ(t.values, fresh.at(name).values);
  }
  // And they are the released values: the first block's temporal weight, read both ways.
  auto released = readTensors(releasedWeights());
  EXPECT_EQ(old.at("motion_mlp.mlps.0.fc0.fc.weight").values,
            released.at("motion_transformer.transformer.0.fc0.fc.weight").values);
  EXPECT_EQ(canonicalSimlpeName("motion_transformer.transformer.47.norm0.beta"),
            "motion_mlp.mlps.47.norm0.beta");
  EXPECT_EQ(canonicalSimlpeName("motion_fc_in.weight"), "motion_fc_in.weight");
}

TEST(SimlpeImport, BadFilesAreRefusedWithTheErrorContract) {
  const std::string root = scratchDir("simlpe-bad");
  struct Case {
    std::string file, what, extra;
  };
  const Case cases[] = {
      {"truncated.pth", "zip", ""},
      {"wrong_frames.pt", "'motion_mlp.mlps.0.fc0.fc.weight' has shape [40, 40], expected [50, 50]",
       ""},
      {"fewer_blocks.pt", "weights lack 'motion_mlp.mlps.47.fc0.fc.weight'", ""},
      {"both_spellings.pt", "weights hold 'motion_mlp.mlps.0.fc0.fc.weight' twice", ""},
      // A siMLPe file read as another architecture, and the other way round.
      {"new_spelling.pt", "weights lack 'gc1.weight'", "ltd"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string out = root + "/" + c.file + ".ckpt";
    const std::string arch = c.extra.empty() ? "simlpe --preset h36m-3d-50-25" : c.extra;
    auto r = runProcess(shellQuote(mocastBinary()) + " import-pytorch --arch " + arch + " " +
                        shellQuote(simlpeFixtures() + "/" + c.file) +
                        (c.extra.empty() ? "" : " --preset h36m-3d-10-10") + " --out " +
                        shellQuote(out));
    expectCliError(r, c.file, c.what);
    EXPECT_FALSE(fs::exists(out));
  }
  // --arch ltd names no preset of its own.
  auto r = runProcess(shellQuote(mocastBinary()) + " import-pytorch --arch ltd " +
                      shellQuote(releasedWeights()) + " --out " + shellQuote(root + "/x"));
  expectCliError(r, "command-line", "--arch ltd needs a --preset");
  // A provenance that describes another file.
  const std::string provenance = root + "/provenance.json";
  writeText(provenance, R"({"repository": "someone/else", "sha256": "00"})");
  r = runProcess(shellQuote(mocastBinary()) + " import-pytorch --arch simlpe " +
                 shellQuote(releasedWeights()) + " --provenance " + shellQuote(provenance) +
                 " --out " + shellQuote(root + "/y"));
  expectCliError(r, "h36m_model_40000.pth", "sha256 is " + std::string(kReleasedSha256));
  EXPECT_FALSE(fs::exists(root + "/y"));
}

// assets/checkpoints/simlpe-h36m-3d-50-25 holds the released tensors, written by mocast (not a
// copy of the file), and names where they came from.
TEST(SimlpeImport, CommittedCheckpointIsTheReleaseWithItsSource) {
  const std::string dir = sourceDir() + "/assets/checkpoints/simlpe-h36m-3d-50-25";
  auto meta = readMeta(dir);
  ASSERT_TRUE(meta.ok()) << meta.error().format();
  EXPECT_EQ(meta->spec.arch, Arch::Simlpe);
  EXPECT_EQ(meta->weightsDtype, "float32");
  const nlohmann::json& s = meta->source;
  EXPECT_EQ(s.value("repository", ""), "dulucas/siMLPe");
  EXPECT_EQ(s.value("commit", ""), "c92c537e833443aa55554e4f7956838746550187");
  EXPECT_EQ(s.value("file", ""), "checkpoints/h36m_model_40000.pth");
  EXPECT_EQ(s.value("sha256", ""), kReleasedSha256);
  EXPECT_EQ(sha256Hex(readText(releasedWeights())), kReleasedSha256);
  EXPECT_EQ(s["licence"].value("name", ""), "MIT");
  EXPECT_NE(s["licence"].value("copyright", "").find("2022 Yuming Du"), std::string::npos);
  EXPECT_EQ(s["training_data"]["subjects"], nlohmann::json::array({"S1", "S6", "S7", "S8", "S9"}));
  const std::string committed = readText(dir + "/weights.pt");
  EXPECT_NE(sha256Hex(committed), kReleasedSha256);
  auto mine = readTensors(dir + "/weights.pt"), released = readTensors(releasedWeights());
  ASSERT_EQ(mine.size(), released.size());
  for (const auto& [name, t] : released)
    EXPECT_EQ(mine.at(canonicalSimlpeName(name)).values, t.values);
}

TEST(SimlpeEval, Hri256ReproducesTheReferencePerAction) {
  const std::string out = scratchDir("simlpe-eval") + "/ckpt";
  ASSERT_EQ(runProcess(shellQuote(mocastBinary()) + " import-pytorch --arch simlpe " +
                       shellQuote(releasedWeights()) + " --out " + shellQuote(out))
                .status,
            0);
  auto r =
      runProcess(shellQuote(mocastBinary()) + " eval --checkpoint " + shellQuote(out) +
                 " --protocol hri256 --data " + shellQuote(sharedData() + "/h36m") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json mine = nlohmann::json::parse(r.out);
  nlohmann::json ref =
      runReferenceJson("simlpe_reference.py", "eval " + shellQuote(releasedWeights()) + " " +
                                                  shellQuote(sharedData() + "/h36m"));
  ASSERT_TRUE(ref.is_object());
  EXPECT_EQ(mine["horizons_ms"], ref["horizons_ms"]);
  EXPECT_EQ(mine["horizons_ms"], nlohmann::json::array({80, 160, 320, 400, 560, 1000}));
  ASSERT_EQ(mine["actions"].size(), 11u);
  std::map<std::string, nlohmann::json> refRows;
  for (const auto& row : ref["rows"]) refRows[row["action"]] = row;
  int compared = 0;
  double worst = 0;
  for (const auto& row : mine["rows"]) {
    const std::string action = row["action"];
    SCOPED_TRACE(action);
    ASSERT_TRUE(refRows.count(action));
    EXPECT_EQ(row["windows"], action == "average" ? 2816 : 256);
    for (size_t h = 0; h < row["mpjpe_mm"].size(); ++h) {
      double d = std::fabs(row["mpjpe_mm"][h].get<double>() -
                           refRows[action]["mpjpe_mm"][h].get<double>());
      worst = std::max(worst, d);
      EXPECT_LE(d, 0.05) << "at " << mine["horizons_ms"][h] << " ms";
      ++compared;
    }
  }
  EXPECT_EQ(compared, 12 * 6);
  std::printf("[ measured ] siMLPe hri256: largest per-action difference to PyTorch %.4f mm\n",
              worst);
  // Beside the paper's averages, labelled as averages over its 15 actions.
  bool published = false;
  for (const auto& row : mine["published"])
    published = published || (row["model"] == "siMLPe (published)" &&
                              row["action"] == "average (as published, 15 actions)" &&
                              row["mpjpe_mm"][0] == 9.6 && row["mpjpe_mm"][5] == 109.4);
  EXPECT_TRUE(published) << mine["published"].dump();
}

// LearnTraj observes 10 frames, siMLPe 50: together, each sees the end of the windows drawn for 50
// observed frames, so LearnTraj scores exactly what it scores alone (the protocol's windows for
// 10 observed frames end at the same frame), under both protocols.
TEST(SimlpeEval, ModelsOfOtherInputLengthsPredictTheSameFrames) {
  const std::string ltd = sourceDir() + "/assets/checkpoints/ltd-h36m-3d-10-10";
  const std::string simlpe = sourceDir() + "/assets/checkpoints/simlpe-h36m-3d-50-25";
  for (const char* protocol : {"ltd8", "hri256"}) {
    SCOPED_TRACE(protocol);
    auto eval = [&](const std::string& checkpoints) {
      auto r = runProcess(shellQuote(mocastBinary()) + " eval " + checkpoints + " --protocol " +
                          protocol + " --data " + shellQuote(sharedData() + "/h36m") + " --json");
      EXPECT_EQ(r.status, 0) << r.err;
      return nlohmann::json::parse(r.out, nullptr, false);
    };
    nlohmann::json alone = eval("--checkpoint " + shellQuote(ltd));
    nlohmann::json both =
        eval("--checkpoint " + shellQuote(ltd) + " --checkpoint " + shellQuote(simlpe));
    ASSERT_FALSE(alone.is_discarded() || both.is_discarded());
    int same = 0;
    for (const auto& a : alone["rows"])
      for (const auto& b : both["rows"])
        if (b["model"] == a["model"] && b["action"] == a["action"]) {
          for (size_t h = 0; h < a["mpjpe_mm"].size(); ++h)
            EXPECT_EQ(a["mpjpe_mm"][h], b["mpjpe_mm"][h]) << a["action"];
          ++same;
        }
    EXPECT_EQ(same, 12);
    EXPECT_NE(both["note"].get<std::string>().find("each model observes its own number of frames"),
              std::string::npos)
        << both["note"];
    EXPECT_EQ(alone["note"].get<std::string>().find("its own number"), std::string::npos);
  }
}

}  // namespace
}  // namespace mocast::model
