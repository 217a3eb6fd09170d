// LTD-style evaluation (see evaluate.h).
#include "model/evaluate.h"

#include <cassert>
#include <cmath>
#include <cstring>
#include <map>

namespace mocast::model {

std::vector<int> horizonFrames(int outputN) {
  std::vector<int> f;
  for (int h : {1, 3, 7, 9, 13, 24})
    if (h < outputN) f.push_back(h);
  return f;
}

std::vector<int> horizonMs(int outputN, double frameMs) {
  std::vector<int> ms;
  for (int f : horizonFrames(outputN)) ms.push_back(int(std::lround((f + 1) * frameMs)));
  return ms;
}

std::vector<std::vector<float>> windowErrors(Predictor& predictor, const TestSet& set) {
  const PredictorInfo& info = predictor.info();
  const motion::JointSet& js = info.jointSet;
  const int inN = info.spec.inputN, outN = info.spec.outputN, nodes = js.nodeCount();
  const int joints = js.skeletonJoints;
  // The model sees the last inN of the window's observed frames (docs/models.md §12.5).
  const int skip = set.inputN - inN;
  assert(skip >= 0 && "the test set observes fewer frames than the model");
  std::vector<std::vector<float>> errors(set.windows.size());
  const int batchSize = 128;
  for (size_t start = 0; start < set.windows.size(); start += batchSize) {
    int batch = int(std::min(set.windows.size() - start, size_t(batchSize)));
    std::vector<float> in(size_t(batch) * inN * nodes), fut(size_t(batch) * outN * nodes);
    for (int b = 0; b < batch; ++b) {
      const TestWindow& w = set.windows[start + b];
      const motion::Positions& seq = set.split.sequences[w.sequence];
      for (int t = 0; t < inN; ++t)
        for (size_t k = 0; k < js.used.size(); ++k)
          std::memcpy(&in[(size_t(b) * inN + t) * nodes + 3 * k],
                      seq.at(w.firstFrame + skip + t, js.used[k]), 3 * sizeof(float));
    }
    predictor.predictNodes(in.data(), batch, fut.data());
    std::vector<float> frame(size_t(joints) * 3);
    for (int b = 0; b < batch; ++b) {
      const TestWindow& w = set.windows[start + b];
      const motion::Positions& seq = set.split.sequences[w.sequence];
      std::vector<float>& e = errors[start + b];
      e.resize(outN);
      for (int t = 0; t < outN; ++t) {
        const float* truth = seq.at(w.firstFrame + set.inputN + t, 0);
        std::memcpy(frame.data(), truth, frame.size() * sizeof(float));
        scatterNodes(js, &fut[(size_t(b) * outN + t) * nodes], frame.data());
        double sum = 0;
        for (int j = 0; j < joints; ++j) {
          double dx = frame[3 * j] - truth[3 * j], dy = frame[3 * j + 1] - truth[3 * j + 1],
                 dz = frame[3 * j + 2] - truth[3 * j + 2];
          sum += std::sqrt(dx * dx + dy * dy + dz * dz);
        }
        e[t] = float(sum / joints);
      }
    }
  }
  return errors;
}

std::vector<double> meanErrorPerFrame(Predictor& predictor, const TestSet& set) {
  auto errors = windowErrors(predictor, set);
  std::vector<double> mean(predictor.info().spec.outputN, 0.0);
  for (const auto& e : errors)
    for (size_t t = 0; t < e.size(); ++t) mean[t] += e[t] / double(errors.size());
  return mean;
}

EvalTable evaluate(const std::vector<Predictor*>& predictors, const TestSet& set) {
  EvalTable table;
  table.protocol = set.protocol;
  table.dataset = set.dataset;
  table.actions = set.actions;
  table.incomplete = set.incomplete;
  int maxOut = 0;
  for (Predictor* p : predictors) maxOut = std::max(maxOut, p->info().spec.outputN);
  std::vector<int> frames = horizonFrames(maxOut);
  table.horizonsMs = horizonMs(maxOut, set.frameMs);
  for (Predictor* p : predictors) {
    auto errors = windowErrors(*p, set);
    const int outN = p->info().spec.outputN;
    std::vector<std::optional<double>> avg(frames.size());
    std::vector<double> avgSum(frames.size(), 0.0);
    for (const std::string& action : set.actions) {
      EvalRow row{p->info().name, action, std::vector<std::optional<double>>(frames.size()), 0};
      std::vector<double> sum(frames.size(), 0.0);
      for (size_t w = 0; w < set.windows.size(); ++w) {
        if (set.windows[w].action != action) continue;
        ++row.windows;
        for (size_t h = 0; h < frames.size(); ++h)
          if (frames[h] < outN) sum[h] += errors[w][frames[h]];
      }
      for (size_t h = 0; h < frames.size(); ++h)
        if (frames[h] < outN && row.windows > 0) {
          row.mpjpe[h] = sum[h] / row.windows;
          avgSum[h] += *row.mpjpe[h];
        }
      table.rows.push_back(row);
    }
    EvalRow average{p->info().name, "average", std::vector<std::optional<double>>(frames.size()),
                    0};
    for (size_t h = 0; h < frames.size(); ++h)
      if (frames[h] < outN && !set.actions.empty())
        average.mpjpe[h] = avgSum[h] / set.actions.size();
    for (const TestWindow& w : set.windows) (void)w, ++average.windows;
    table.rows.push_back(average);
  }
  return table;
}

}  // namespace mocast::model
