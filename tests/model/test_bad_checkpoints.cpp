// Weights files in every form people have, good and bad (made by gcn_reference.py): through the
// C++ API (readStateDict + applyStateDict) and through `mocast import-pytorch` / `mocast eval
// --checkpoint` as subprocesses. Good forms import and give PyTorch's output: the zip
// torch.save(model.state_dict()) OrderedDict (which LibTorch's pickle_load crashes on), LTD's
// {'epoch', 'lr', 'err': numpy.float64, 'state_dict', 'optimizer'} layout, and a legacy pre-1.6
// file (through tools/convert_legacy_checkpoint.py). Bad forms give exit status 2, a
// `FILE:LINE:COL: error:` line and a `hint:` line, never a crash, and write nothing.
#include <gtest/gtest.h>

#include "torch_test_util.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;
namespace fs = std::filesystem;

std::string checkpointFile(const std::string& name) {
  return gcnFixtures() + "/checkpoints/" + name;
}

ModelSpec ltdH36m() {
  ModelSpec s;
  EXPECT_TRUE(applyPreset("h36m-3d-10-10", s));
  return s;
}

// The eval output of `net` on the reference input, against PyTorch's.
void expectReferenceOutput(GcnNet& net) {
  auto io = readTensors(checkpointFile("reference_io.pt"));
  torch::Tensor x = tensorNamed(io, "input_dct"), ref = tensorNamed(io, "output_eval");
  net.eval();
  torch::NoGradGuard guard;
  torch::Tensor out = batchMajor(net.forward(nodeMajor(x)));
  EXPECT_LE(maxAbsDiff(out, ref),
            1e-5 * std::max(1.0, maxAbs(ref - x)) + 2 * float32Ulp(maxAbs(ref)));
}

Status applyFile(const std::string& file, const ModelSpec& spec, std::string* layout = nullptr) {
  auto sd = readStateDict(file);
  if (!sd) return sd.error();
  if (layout) *layout = sd->layout;
  auto net = makeNet(spec);
  MOCAST_TRY(applyStateDict(*net, *sd, file));
  expectReferenceOutput(*net);
  return okStatus();
}

TEST(BadCheckpoints, GoodFormsLoadThroughTheApi) {
  std::string layout;
  Status s = applyFile(checkpointFile("ordered_dict.pt"), ltdH36m(), &layout);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().format());
  EXPECT_EQ(layout, "OrderedDict");
  s = applyFile(checkpointFile("ltd_layout.pth.tar"), ltdH36m(), &layout);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().format());
  EXPECT_EQ(layout, "checkpoint[state_dict]");
}

struct ApiCase {
  const char* file;
  const char* what;  // expected in Error::what
  const char* hint;  // expected in Error::hint
  bool readFails;    // the reader already refuses it (else applyStateDict does)
};

TEST(BadCheckpoints, BadFormsGiveClearApiErrors) {
  const ApiCase cases[] = {
      {"truncated.pt", "zip", "torch.save", true},
      {"legacy.pth.tar", "legacy (pre-1.6)", "tools/convert_legacy_checkpoint.py", true},
      {"other_preset.pt", "'gc1.weight' has shape [30, 256], expected [15, 256]", "--preset",
       false},
      {"nan.pt", "'gcbs.3.gc1.weight' holds NaN", "earlier checkpoint", false},
      {"dense.pt", "weights lack 'gc1.weight'", "--arch", false},
  };
  for (const ApiCase& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = checkpointFile(c.file);
    auto sd = readStateDict(path);
    ASSERT_EQ(sd.ok(), !c.readFails) << (sd.ok() ? "" : sd.error().format());
    Error e;
    if (c.readFails) {
      e = sd.error();
    } else {
      auto net = makeNet(ltdH36m());
      Status s = applyStateDict(*net, *sd, path);
      ASSERT_FALSE(s.ok());
      e = s.error();
    }
    EXPECT_EQ(e.file, path);
    EXPECT_NE(e.what.find(c.what), std::string::npos) << e.what;
    EXPECT_NE(e.hint.find(c.hint), std::string::npos) << e.hint;
  }
  // Every truncation of a good file is refused without a crash (a zip's central directory is at
  // its end, so most cuts fail in libzip; a few leave a readable archive with missing records).
  std::string good = readText(checkpointFile("ordered_dict.pt"));
  for (size_t cut :
       {size_t(0), size_t(3), size_t(100), good.size() / 3, good.size() - 22, good.size() - 1}) {
    auto sd = readStateDictBytes(std::string_view(good).substr(0, cut), "cut.pt");
    EXPECT_FALSE(sd.ok()) << "cut at " << cut;
  }
  // A record whose header claims far more bytes than it stores is refused before anything is
  // allocated for it. The files are fuzz_state_dict's: reading them once took 20 s or 1.7 GB.
  for (const char* name : {"timeout-fe19244b14081182bc9cd03339ee422d9b77b724",
                           "oom-b5bcddf1ac41522c9f3e22dc7c438253641f797a"}) {
    SCOPED_TRACE(name);
    std::string forged =
        readText(testing::sourceDir() + "/tests/fuzz/regressions/state_dict/" + name);
    auto sd = readStateDictBytes(forged, "forged.pt");
    ASSERT_FALSE(sd.ok());
    EXPECT_NE(sd.error().what.find("claims"), std::string::npos) << sd.error().what;
  }
}

std::string importCommand(const std::string& file, const std::string& arch, const std::string& out,
                          const std::string& preset = "h36m-3d-10-10") {
  return shellQuote(mocastBinary()) + " import-pytorch " + shellQuote(file) + " --arch " + arch +
         " --preset " + preset + " --out " + shellQuote(out);
}

TEST(BadCheckpoints, ImportCommandAcceptsTheFormsPeopleHave) {
  const std::string root = scratchDir("import-good");
  // Run from a folder that is not the repository root: the legacy converter must still be found.
  const std::pair<const char*, const char*> files[] = {
      {"ordered_dict.pt", "OrderedDict"},
      {"ltd_layout.pth.tar", "checkpoint[state_dict]"},
      {"legacy.pth.tar", "dict"}};
  for (const auto& [file, layout] : files) {
    SCOPED_TRACE(file);
    const std::string out = root + "/" + file + ".ckpt";
    auto r = runProcess(importCommand(checkpointFile(file), "ltd", out), root);
    ASSERT_EQ(r.status, 0) << r.err;
    auto meta = readMeta(out);
    ASSERT_TRUE(meta.ok()) << meta.error().format();
    EXPECT_EQ(meta->parameters, 2545015);
    EXPECT_EQ(meta->training.value("layout", ""), layout);
    bool converted =
        meta->training.value("imported_from", "").find("converted from the legacy format") !=
        std::string::npos;
    EXPECT_EQ(converted, std::string(file) == "legacy.pth.tar");
    auto predictor = loadGcnPredictor(out);
    ASSERT_TRUE(predictor.ok()) << predictor.error().format();
    expectReferenceOutput((*predictor)->net());
  }
}

TEST(BadCheckpoints, LegacyConverterWritesAZipStateDictWithBatchCounters) {
  const std::string root = scratchDir("convert-legacy");
  const std::string out = root + "/converted.pt";
  auto r = runProcess(std::string(kPython) + " " +
                      shellQuote(sourceDir() + "/tools/convert_legacy_checkpoint.py") + " " +
                      shellQuote(checkpointFile("legacy.pth.tar")) + " " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  auto legacy = readText(checkpointFile("legacy.pth.tar"));
  EXPECT_EQ(sniffCheckpointFile(legacy), CheckpointFileKind::LegacyPickle);
  auto sd = readStateDict(out);
  ASSERT_TRUE(sd.ok()) << sd.error().format();
  EXPECT_EQ(sd->layout, "dict");
  // The legacy file (as PyTorch 0.3.1 wrote it) has no num_batches_tracked; the converter adds
  // them.
  const TensorData* tracked = sd->find("gcbs.11.bn2.num_batches_tracked");
  ASSERT_NE(tracked, nullptr);
  EXPECT_EQ(tracked->storedAs, DType::Int64);
  EXPECT_EQ(sd->find("gc7.weight")->storedAs, DType::Float32);
  EXPECT_EQ(sd->tensors.size(),
            2u * 3 + 12 * 2 * 3 + (1 + 24) * 5);  // gc1/gc7, 24 block convs, 25 BNs
  // A file that is not a checkpoint at all: a clear message, status 1.
  const std::string junk = root + "/junk.pt";
  writeText(junk, "not a pickle");
  auto bad = runProcess(std::string(kPython) + " " +
                        shellQuote(sourceDir() + "/tools/convert_legacy_checkpoint.py") + " " +
                        shellQuote(junk) + " " + shellQuote(root + "/never.pt"));
  EXPECT_NE(bad.status, 0);
  EXPECT_FALSE(fs::exists(root + "/never.pt"));
}

struct CliCase {
  const char* file;
  const char* arch;
  const char* what;
};

TEST(BadCheckpoints, ImportCommandRefusesBadFilesCleanly) {
  const std::string root = scratchDir("import-bad");
  const CliCase cases[] = {
      {"truncated.pt", "ltd", "zip"},
      {"other_preset.pt", "ltd", "has shape [30, 256], expected [15, 256]"},
      {"nan.pt", "ltd", "holds NaN or infinite values"},
      {"dense.pt", "ltd", "weights lack 'gc1.weight'"},
      {"ordered_dict.pt", "dense", "weights lack 'gc_in.weight'"},
      {"missing.pt", "ltd", "cannot open file"},
      // Legacy magic, so it goes to the converter, which fails: its reason is in the message.
      {"legacy_truncated.pth.tar", "ltd", "tools/convert_legacy_checkpoint.py could not convert: "},
  };
  for (const CliCase& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string out = root + "/" + c.file + ".ckpt";
    expectCliError(runProcess(importCommand(checkpointFile(c.file), c.arch, out)), c.file, c.what);
  }
  auto wrongPreset = runProcess(
      importCommand(checkpointFile("ordered_dict.pt"), "ltd", root + "/x", "h36m-3d-10-11"));
  expectCliError(wrongPreset, "command-line", "unknown --preset");
  auto wrongArch = runProcess(importCommand(checkpointFile("ordered_dict.pt"), "gru", root + "/y"));
  expectCliError(wrongArch, "command-line", "--arch must be ltd, dense or simlpe");
  EXPECT_TRUE(fs::is_empty(root)) << "a failing import wrote something";
}

TEST(BadCheckpoints, EvalCommandRefusesBadWeightsCleanly) {
  // A good imported checkpoint, then copies whose weights.pt is replaced by a bad file.
  const std::string root = scratchDir("eval-bad-weights");
  const std::string good = root + "/good";
  auto r = runProcess(importCommand(checkpointFile("ordered_dict.pt"), "ltd", good));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file :
       {"truncated.pt", "other_preset.pt", "nan.pt", "dense.pt", "legacy.pth.tar"}) {
    SCOPED_TRACE(file);
    const std::string dir = root + "/" + file + ".ckpt";
    fs::create_directories(dir);
    fs::copy_file(good + "/meta.json", dir + "/meta.json");
    fs::create_symlink(checkpointFile(file), dir + "/weights.pt");
    auto e = runProcess(shellQuote(mocastBinary()) + " eval --checkpoint " + shellQuote(dir) +
                        " --data " + shellQuote(sharedData() + "/h36m"));
    expectCliError(e, std::string(file) + ".ckpt/weights.pt", "");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
  }
  // And the good one evaluates.
  auto ok = runProcess(shellQuote(mocastBinary()) + " eval --json --checkpoint " +
                       shellQuote(good) + " --data " + shellQuote(sharedData() + "/h36m"));
  EXPECT_EQ(ok.status, 0) << ok.err;
}

}  // namespace
}  // namespace mocast::model
