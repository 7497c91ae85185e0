// `aisketch sketch` and `aisketch draw` end to end through the real binary, on the project's own face
// photo: every named output, the universal path, and bad photos refused with one line and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/run_command.hpp"
#include "tests/support/synthetic_sketches.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;
using testing::run_aisketch;

const std::string demo_face() { return testing::data_dir() + "/fixtures/demo_face.jpg"; }

class DrawCommand : public ::testing::Test {
 protected:
  fs::path dir = testing::temp_dir("draw");
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(DrawCommand, SketchWritesTheAlignedPhotoMasksAndOneSketchPerAlternative) {
  const fs::path out = dir / "sketch";
  const auto r = run_aisketch({"sketch", demo_face(), "-o", out.string(), "--alternatives", "3", "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["path"], "face");
  for (const std::string name : {"aligned.png", "parsing.png", "sparsity_mask.png", "sketch_1.png", "sketch_2.png",
                                 "sketch_3.png", "sketch.json"}) {
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  const cv::Mat aligned = cv::imread((out / "aligned.png").string());
  EXPECT_EQ(aligned.size(), cv::Size(512, 680));
  std::set<std::string> styles;
  for (const auto& c : report["candidates"]) {
    styles.insert(c["style"].get<std::string>());
    const cv::Mat s = cv::imread((out / c["file"].get<std::string>()).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(s.type(), CV_8UC1);
    EXPECT_EQ(cv::countNonZero((s != 0) & (s != 255)), 0) << "binary";
    EXPECT_GT(c["ink_fraction"].get<double>(), 0.001);
  }
  EXPECT_EQ(styles.size(), 3u);
}

TEST_F(DrawCommand, TheTrainedNetworkIsTheDefaultWhenItsEncoderIsFound) {
  AISKETCH_REQUIRE_SHARED(shared);
  const fs::path out = dir / "adain";
  const auto r =
      run_aisketch({"sketch", demo_face(), "-o", out.string(), "--json", "-q"}, {"AISKETCH_SHARED=" + shared});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["synthesizer"], "adain");
  EXPECT_EQ(report["synthesis_runtime"], "onednn");
  EXPECT_EQ(report["brows_from"], "photo");
  EXPECT_GE(report["candidates"][0]["brows_replaced"].get<int>(), 1);
  EXPECT_EQ(report["candidates"][0]["style"], "paper-1");
  // Any sketch image as the style, and the hair from another.
  const std::string style = testing::data_dir() + "/fixtures/demo_portrait.png";
  const auto styled = run_aisketch(
      {"sketch", demo_face(), "-o", (dir / "styled").string(), "--style", style, "--hair-style", style, "--json", "-q"},
      {"AISKETCH_SHARED=" + shared});
  ASSERT_EQ(styled.exit_code, 0) << styled.err;
  EXPECT_EQ(nlohmann::json::parse(styled.out)["candidates"][0]["style"], "demo_portrait");
  const auto blank_style = run_aisketch(
      {"sketch", demo_face(), "-o", (dir / "blank").string(), "--style", (dir / "none.png").string(), "-q"},
      {"AISKETCH_SHARED=" + shared});
  EXPECT_EQ(blank_style.exit_code, 2) << blank_style.err;
  EXPECT_FALSE(fs::exists(dir / "blank"));
}

// A data folder like the repository's, with models/ rebuilt by `models` (symlinks to the real files).
fs::path data_copy(const fs::path& dir, const std::function<void(const fs::path& models)>& models) {
  const fs::path data = dir / "data";
  fs::create_directories(data / "models");
  for (const auto& e : fs::directory_iterator(testing::data_dir())) {
    if (e.path().filename() != "models") fs::create_directory_symlink(e.path(), data / e.path().filename());
  }
  for (const auto& e : fs::directory_iterator(fs::path(testing::data_dir()) / "models")) {
    if (e.path().filename() != "cd-vgg19-16x") fs::create_symlink(e.path(), data / "models" / e.path().filename());
  }
  models(data / "models");
  return data;
}

TEST_F(DrawCommand, WithoutSharedTheNetworkDrawsFromTheCommittedEncoder) {
  const std::vector<std::string> no_shared = {"AISKETCH_SHARED=" + (dir / "no-shared").string(), "HOME=" + dir.string(),
                                              "AISKETCH_ENCODER="};
  const fs::path out = dir / "draw";
  const auto r = run_aisketch({"draw", demo_face(), "-o", out.string(), "--json", "-q"}, no_shared);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["vision"]["synthesizer"], "adain") << r.out;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

TEST_F(DrawCommand, ADamagedEncoderIsRefusedByItsChecksum) {
  const fs::path data = data_copy(dir, [](const fs::path& models) {
    fs::create_directories(models / "cd-vgg19-16x");
    fs::copy_file(fs::path(testing::data_dir()) / "models/cd-vgg19-16x/encoder4_distilled.safetensors",
                  models / "cd-vgg19-16x/encoder4_distilled.safetensors");
    std::fstream f(models / "cd-vgg19-16x/encoder4_distilled.safetensors",
                   std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(5000);
    f.put('\x55');
  });
  const auto r = run_aisketch({"sketch", demo_face(), "-o", (dir / "damaged").string(), "-q"},
                              {"AISKETCH_DATA=" + data.string(), "AISKETCH_SHARED=" + (dir / "no-shared").string(),
                               "HOME=" + dir.string(), "AISKETCH_ENCODER="});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("SHA-256"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "damaged"));
}

TEST_F(DrawCommand, WithoutTheEncoderTheClassicalSynthesizerTakesOverWithOneWarning) {
  const fs::path data = data_copy(dir, [](const fs::path&) {});
  const std::vector<std::string> no_encoder = {"AISKETCH_DATA=" + data.string(),
                                               "AISKETCH_SHARED=" + (dir / "no-shared").string(),
                                               "HOME=" + dir.string(), "AISKETCH_ENCODER="};
  const auto r = run_aisketch(
      {"sketch", demo_face(), "-o", (dir / "fallback").string(), "--alternatives", "2", "--json", "-q"}, no_encoder);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["synthesizer"], "xdog");
  const auto first = r.err.find("warning:");
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("warning:", first + 1), std::string::npos) << "warned more than once: " << r.err;
  EXPECT_NE(r.err.find("cd-vgg19-16x"), std::string::npos);
  const auto forced =
      run_aisketch({"sketch", demo_face(), "-o", (dir / "forced").string(), "--synth", "adain", "-q"}, no_encoder);
  EXPECT_EQ(forced.exit_code, 2);
  EXPECT_NE(forced.err.find("encoder"), std::string::npos) << forced.err;
  const auto bad =
      run_aisketch({"sketch", demo_face(), "-o", (dir / "bad").string(), "--synth", "neural", "-q"}, no_encoder);
  EXPECT_EQ(bad.exit_code, 2);
  const auto missing_model = run_aisketch(
      {"sketch", demo_face(), "-o", (dir / "m").string(), "--model", (dir / "absent.safetensors").string(), "-q"});
  EXPECT_EQ(missing_model.exit_code, 2);
  EXPECT_NE(missing_model.err.find("absent.safetensors"), std::string::npos) << missing_model.err;
  // A corrupt model file is the user's file: exit 2, naming it.
  const fs::path corrupt = dir / "corrupt.safetensors";
  std::ofstream(corrupt) << "not a model at all, just text that is long enough";
  const auto bad_model =
      run_aisketch({"sketch", demo_face(), "-o", (dir / "c").string(), "--model", corrupt.string(), "-q"});
  EXPECT_EQ(bad_model.exit_code, 2) << bad_model.err;
  EXPECT_NE(bad_model.err.find("corrupt.safetensors"), std::string::npos) << bad_model.err;
}

// The binary loads libtorch only through its module: without the module the network cannot run, and
// the message says which file it looked for.
// The network runs on OpenCV's dnn module by default: no libtorch module is needed to draw with it.
// Asked to run on libtorch without the module, the message names the module's path.
TEST_F(DrawCommand, WithoutTheNetworksModuleTheMessageNamesIt) {
  const std::string absent = (dir / "libaisketch_torch.so").string();
  const auto r = run_aisketch(
      {"sketch", demo_face(), "-o", (dir / "s").string(), "--synth", "adain", "--synthesis-runtime", "libtorch", "-q"},
      {"AISKETCH_TORCH_MODULE=" + absent});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(absent), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s" / "sketch_1.png"));
  const auto dnn = run_aisketch({"sketch", demo_face(), "-o", (dir / "d").string(), "--synth", "adain", "-q"},
                                {"AISKETCH_TORCH_MODULE=" + absent});
  EXPECT_EQ(dnn.exit_code, 0) << "the network on OpenCV's dnn module needs no libtorch: " << dnn.err;
  EXPECT_TRUE(fs::exists(dir / "d" / "sketch_1.png"));
  const auto bad = run_aisketch({"sketch", demo_face(), "-o", (dir / "b").string(), "--synthesis-runtime", "onnx"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--synthesis-runtime"), std::string::npos) << bad.err;
  const auto xdog = run_aisketch({"sketch", demo_face(), "-o", (dir / "x").string(), "--synth", "xdog", "-q"},
                                 {"AISKETCH_TORCH_MODULE=" + absent});
  EXPECT_EQ(xdog.exit_code, 0) << "the classical synthesizer needs no module: " << xdog.err;
}

TEST_F(DrawCommand, DrawGoesFromPhotoToCheckedGcode) {
  const fs::path out = dir / "draw";
  const auto r = run_aisketch({"draw", demo_face(), "-o", out.string(), "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report["vision"]["path"], "face");
  EXPECT_GT(report["strokes"].get<int>(), 3);
  EXPECT_GT(report["time_s"]["planned"].get<double>(), 1.0);
  EXPECT_EQ(report["cleanup"]["steps"], "all")
      << "a parsed portrait gets every clean-up step, its features drawn as traced";
  for (const auto& name : report["outputs"]) EXPECT_TRUE(fs::exists(out / name.get<std::string>())) << name;
  EXPECT_NE(testing::slurp(out / "drawing.gcode").find("G1"), std::string::npos);
}

// The demo photo (NASA, public domain): the sitter's face is found, not the mission badge on her suit
// that dlib also takes for a face of the same size, and overview.png shows photo, sketch and drawing.
TEST_F(DrawCommand, TheDemoPhotoIsDrawnFromTheSittersFaceWithAnOverview) {
  const fs::path out = dir / "astronaut";
  const auto r =
      run_aisketch({"draw", testing::data_dir() + "/fixtures/astronaut.jpg", "-o", out.string(), "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  ASSERT_TRUE(report["vision"].contains("face"));
  const auto box = report["vision"]["face"]["box"];
  const double cx = box[0].get<double>() + box[2].get<double>() / 2,
               cy = box[1].get<double>() + box[3].get<double>() / 2;
  EXPECT_NEAR(cx, 224, 30) << box;  // her face, measured by hand on the 512 x 512 photo
  EXPECT_NEAR(cy, 125, 30) << box;
  const cv::Mat overview = cv::imread((out / "overview.png").string());
  ASSERT_FALSE(overview.empty());
  EXPECT_GT(overview.cols, 2.5 * overview.rows) << "three panels side by side";
  EXPECT_NE(std::find(report["outputs"].begin(), report["outputs"].end(), "overview.png"), report["outputs"].end());
}

TEST_F(DrawCommand, ATimeBudgetKeepsTheFacialFeaturesAndRefusesWhatTheyCannotFit) {
  const std::string photo = testing::data_dir() + "/fixtures/astronaut.jpg";
  const auto r = run_aisketch({"draw", photo, "-o", (dir / "45").string(), "--time-budget", "45", "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto b = nlohmann::json::parse(r.out)["time_budget"];
  EXPECT_TRUE(b["met"].get<bool>()) << b;
  EXPECT_LE(b["on_arm_s"].get<double>(), 45.0) << b;
  EXPECT_GT(b["essential"].get<int>(), 0) << "the parsing marks brows, eyes, nose and lips: " << b;
  EXPECT_GT(b["strokes_dropped"].get<int>(), 0) << b;
  EXPECT_GT(b["shortest_s"].get<double>(), 0.0) << b;
  // Under what the facial features alone take: refused with that time, nothing written.
  const double shortest = b["shortest_s"].get<double>();
  const auto refused = run_aisketch(
      {"draw", photo, "-o", (dir / "under").string(), "--time-budget", std::to_string(shortest / 2), "-q"});
  EXPECT_EQ(refused.exit_code, 3) << refused.err;
  EXPECT_NE(refused.err.find("the facial features alone take"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "under" / "drawing.gcode"));
}

TEST_F(DrawCommand, APictureWithoutAFaceTakesTheUniversalPath) {
  const fs::path in = dir / "lines.png", out = dir / "universal";
  ASSERT_TRUE(cv::imwrite(in.string(), testing::random_line_drawing(3, {600, 450}, 25, 4).image));
  const auto r = run_aisketch({"sketch", in.string(), "-o", out.string(), "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["path"], "universal");
  EXPECT_TRUE(fs::exists(out / "sketch_1.png"));
  EXPECT_FALSE(fs::exists(out / "parsing.png"));
}

TEST_F(DrawCommand, SendStreamsTheDrawingToTheEmulator) {
  const fs::path out = dir / "send";
  ASSERT_EQ(
      run_aisketch({"plan", testing::data_dir() + "/fixtures/demo_portrait.png", "-o", out.string(), "-q"}).exit_code,
      0);
  const auto r = run_aisketch(
      {"send", (out / "drawing.gcode").string(), "--port", "emulator", "--emulator-speed", "200", "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_EQ(j["next_line"], j["lines"]);
  const auto missing = run_aisketch({"send", (out / "drawing.gcode").string(), "--port", "/dev/aisketch-none"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("cannot open serial port"), std::string::npos) << missing.err;
  std::ofstream(dir / "bad.gcode") << "#1 G1 X1 Yfoo\n";
  const auto bad = run_aisketch({"send", (dir / "bad.gcode").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("malformed word"), std::string::npos) << bad.err;
}

TEST_F(DrawCommand, BadPhotosAndFlagsAreRefusedWithOneLine) {
  std::ofstream(dir / "text.jpg") << "not a photo at all\n";
  std::ofstream(dir / "anim.gif", std::ios::binary) << std::string("GIF89a\x02\0\x02\0\x80\0\0", 13);
  cv::imwrite((dir / "dot.png").string(), cv::Mat(1, 1, CV_8UC3, cv::Scalar(0, 0, 0)));
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"draw", (dir / "text.jpg").string()}, "not a PNG, JPEG"},
      {{"sketch", (dir / "anim.gif").string()}, "GIF"},
      {{"draw", (dir / "dot.png").string()}, "at least 16 px"},
      {{"draw", demo_face(), "--alternatives", "2", "--pick", "3"}, "--pick 3"},
      {{"sketch", demo_face(), "--synth", "magic"}, "--synth"},
      {{"draw", demo_face(), "--landmarks-model", (dir / "none.dat").string()}, "68-landmark model"},
  };
  for (const auto& [args, reason] : cases) {
    const fs::path out = dir / "refused";
    std::vector<std::string> full = args;
    full.insert(full.end(), {"-o", out.string(), "-q"});
    const auto r = run_aisketch(full);
    EXPECT_EQ(r.exit_code, 2) << args[1] << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << args[1];
  }
}

}  // namespace
}  // namespace aisketch
