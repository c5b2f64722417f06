// The learned detector: tiles cover a frame exactly once by their cores; a model of known
// output (p = sigmoid(30 - 100 x), tests/data/models/dark-pixels.onnx) comes back the same
// through the tiles, skipped tiles give 0; `both` is the union of the classical and the learned
// cracks; the committed model gives its golden mask on a committed tiny frame; wrong models
// and options get their one-line errors.
#include "inspect/learned_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "inspect/crack_detector.h"
#include "testing/errors.h"

namespace asip {
namespace {

const std::string kModels = std::string(ASIP_TEST_DATA_DIR) + "/models/";

TEST(TileSpans, HandComputed) {
  // 1280 px in tiles of 736 overlapping by 2 x 16: origins 0 and 544, split at 640.
  const auto a = TileSpans(1280, 736, 16);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0], cv::Vec3i(0, 0, 640));
  EXPECT_EQ(a[1], cv::Vec3i(544, 640, 1280));
  // 200 px in tiles of 64, step 48: origins 0, 48, 96 and 136 (the last one flush with the end).
  const auto b = TileSpans(200, 64, 8);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b[0], cv::Vec3i(0, 0, 56));
  EXPECT_EQ(b[1], cv::Vec3i(48, 56, 104));
  EXPECT_EQ(b[2], cv::Vec3i(96, 104, 148));
  EXPECT_EQ(b[3], cv::Vec3i(136, 148, 200));
  EXPECT_EQ(TileSpans(64, 64, 8), std::vector<cv::Vec3i>{cv::Vec3i(0, 0, 64)});
}

TEST(TileSpans, CoresPartitionTheLengthAwayFromTheTilesInnerEdges) {
  for (int length : {64, 65, 100, 737, 1280, 2001}) {
    for (int tile : {64, 128, 736}) {
      if (tile > length) continue;
      for (int overlap : {0, 4, tile / 4}) {
        const auto s = TileSpans(length, tile, overlap);
        int next = 0;
        for (size_t i = 0; i < s.size(); ++i) {
          EXPECT_EQ(s[i][1], next);
          EXPECT_GE(s[i][0], 0);
          EXPECT_LE(s[i][0] + tile, length);
          // A core keeps `overlap` from its tile's edges, except at the frame's.
          if (i > 0) {
            EXPECT_GE(s[i][1], s[i][0] + overlap);
          }
          if (i + 1 < s.size()) {
            EXPECT_LE(s[i][2], s[i][0] + tile - overlap);
          }
          next = s[i][2];
        }
        EXPECT_EQ(next, length);
      }
    }
  }
}

// Grey ramps and stripes, 200 x 150.
std::vector<uint8_t> Pattern(int w, int h) {
  std::vector<uint8_t> g(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) g[y * w + x] = static_cast<uint8_t>((x * 7 + y * 13) % 256);
  }
  return g;
}

TEST(LearnedModel, KnownModelThroughTilesMatchesItsFormula) {
  const int w = 200, h = 150;
  const std::vector<uint8_t> grey = Pattern(w, h);
  LearnedModel m(kModels + "dark-pixels.onnx", 64, 8);
  cv::Mat search(h, w, CV_8U, cv::Scalar(255));
  search(cv::Rect(0, 0, 56, 56)).setTo(0);  // the first tile's core: skipped
  const cv::Mat p = m.Probabilities(grey, w, h, search);
  ASSERT_EQ(p.rows, h);
  ASSERT_EQ(p.cols, w);
  double worst = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double want = (x < 56 && y < 56)
                              ? 0.0
                              : 1.0 / (1.0 + std::exp(-(30.0 - 100.0 * grey[y * w + x] / 255.0)));
      worst = std::max(worst, std::abs(p.at<float>(y, x) - want));
    }
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(LearnedModel, FrameSmallerThanATileIsPadded) {
  const int w = 50, h = 40;
  const std::vector<uint8_t> grey = Pattern(w, h);
  LearnedModel m(kModels + "dark-pixels.onnx", 736, 16);
  const cv::Mat p = m.Probabilities(grey, w, h, cv::Mat(h, w, CV_8U, cv::Scalar(255)));
  EXPECT_NEAR(p.at<float>(39, 49),
              1.0 / (1.0 + std::exp(-(30.0 - 100.0 * grey[39 * w + 49] / 255.0))), 1e-4);
}

// Background 200 with a faint 2 px line at rows 30-31 (120: relative darkening 0.4, classical
// finds it, the dark-pixels model does not) and a wide dark band at rows 70-99 (40: too wide
// for the black-hat's 15 px kernel, the model finds it).
std::vector<uint8_t> LineAndBand(int w, int h) {
  std::vector<uint8_t> g(static_cast<size_t>(w) * h, 200);
  for (int x = 50; x < 350; ++x) {
    g[30 * w + x] = g[31 * w + x] = 120;
    for (int y = 70; y < 100; ++y) g[y * w + x] = 40;
  }
  return g;
}

TEST(CrackDetector, BothIsTheUnionOfClassicalAndLearned) {
  const int w = 400, h = 130;
  const std::vector<uint8_t> grey = LineAndBand(w, h);
  DetectorOptions o;
  o.model = kModels + "dark-pixels.onnx";
  o.max_width_px = 40;
  o.region_erode_px = 0;
  auto run = [&](const std::string& d) {
    o.detector = d;
    return DetectCracks(grey, w, h, {}, o);
  };
  const DetectionResult c = run("classical"), l = run("learned"), b = run("both");
  ASSERT_EQ(c.cracks.size(), 1u);
  ASSERT_EQ(l.cracks.size(), 1u);
  EXPECT_NEAR(c.cracks[0].polyline.front().y(), 31.0, 1.0);
  EXPECT_NEAR(l.cracks[0].polyline.front().y(), 85.0, 1.5);
  EXPECT_EQ(b.cracks.size(), 2u);
  // Every pixel of either mask is in both's; both's others are classical candidates (below
  // the seed level) joined to the learned band, next to it.
  size_t missing = 0, extra_far = 0, set = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const bool either = c.mask[i] || l.mask[i];
      missing += either && !b.mask[i];
      if (b.mask[i] && !either) extra_far += y < 67 || y > 102;
      set += b.mask[i] != 0;
    }
  }
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(extra_far, 0u);
  EXPECT_GT(set, 250u * 30u);
  EXPECT_GT(l.model_ms, 0.0);
  EXPECT_EQ(c.model_ms, 0.0);
}

TEST(LearnedModel, CommittedModelGivesTheGoldenMask) {
  const cv::Mat frame = cv::imread(kModels + "tiny_frame.png", cv::IMREAD_GRAYSCALE);
  const cv::Mat golden = cv::imread(kModels + "tiny_expected.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(frame.empty());
  ASSERT_EQ(golden.size(), frame.size());
  const std::vector<uint8_t> grey(frame.data, frame.data + frame.total());
  const std::string model = std::string(ASIP_TEST_DATA_DIR) + "/../../models/crack-seg.onnx";
  LearnedModel m(model, 736, 16);
  const cv::Mat p =
      m.Probabilities(grey, frame.cols, frame.rows, cv::Mat(frame.size(), CV_8U, cv::Scalar(255)));
  // torch (the golden) and OpenCV's DNN module agree to rounding; the 0.5 masks to a few pixels
  // whose probability lies within that of the threshold.
  int far = 0, flipped = 0, cracks = 0;
  for (int y = 0; y < frame.rows; ++y) {
    for (int x = 0; x < frame.cols; ++x) {
      const double want = golden.at<uint8_t>(y, x) / 255.0, got = p.at<float>(y, x);
      far += std::abs(got - want) > 2.0 / 255.0;
      flipped += (got >= 0.5) != (want >= 0.5) && std::abs(want - 0.5) > 2.0 / 255.0;
      cracks += want >= 0.5;
    }
  }
  EXPECT_EQ(far, 0);
  EXPECT_EQ(flipped, 0);
  EXPECT_GT(cracks, 20);  // the tiny frame shows a crack the model finds
}

TEST(LearnedModel, WrongModelsGetOneLineErrors) {
  const std::string three = kModels + "three-channels.onnx", cls = kModels + "classifier.onnx";
  EXPECT_EQ(test::ErrorText<InputError>([&] { LearnedModel(three, 736, 16); }),
            three + ": input has 3 channels, the detector feeds 1");
  EXPECT_EQ(test::ErrorText<InputError>([&] { LearnedModel(cls, 736, 16); }),
            cls +
                ": output is 1 x 10 for a 1 x 1 x 64 x 64 input (not a per-pixel map of the "
                "input's size)");
  const std::string text = std::string(ASIP_TEST_DATA_DIR) + "/ros_room.yaml";
  EXPECT_EQ(test::ErrorText<InputError>([&] { LearnedModel(text, 736, 16); }),
            text + ": cannot be read as an ONNX model");
  EXPECT_EQ(test::ErrorText<InputError>([&] { LearnedModel(kModels + "none.onnx", 736, 16); }),
            kModels + "none.onnx: no such model file");
  DetectorOptions o;
  o.detector = "learned";
  o.model = three;
  EXPECT_EQ(test::ErrorText<InputError>([&] { CrackDetector d(o); }),
            three + ": input has 3 channels, the detector feeds 1");
}

TEST(DetectorOptions, LearnedKeysErrors) {
  auto err = [](const nlohmann::json& j) {
    return test::ErrorText<std::runtime_error>([&] { DetectorOptionsFromJson(j); });
  };
  EXPECT_EQ(err({{"detector", "deep"}}),
            "detector: unknown detector 'deep' (one of: classical, learned, both)");
  EXPECT_EQ(err({{"probability_threshold", 1.0}}), "probability_threshold: 1 is not in (0, 1)");
  EXPECT_EQ(err({{"tile_px", 100}}), "tile_px: 100 is not a multiple of 32");
  EXPECT_EQ(err({{"tile_overlap_px", 200}}), "tile_overlap_px: 200 is not in [0, 184]");
  EXPECT_EQ(err({{"model", 3}}), "model: not a string");
  const DetectorOptions o = DetectorOptionsFromJson({{"detector", "both"},
                                                     {"model", "m.onnx"},
                                                     {"probability_threshold", 0.3},
                                                     {"tile_px", 256}});
  EXPECT_EQ(o.detector, "both");
  EXPECT_EQ(o.model, "m.onnx");
  EXPECT_EQ(o.probability_threshold, 0.3);
  EXPECT_EQ(o.tile_px, 256);
  EXPECT_EQ(DetectorOptionsFromJson(DetectorOptionsToJson(o)).model, "m.onnx");
}

}  // namespace
}  // namespace asip
