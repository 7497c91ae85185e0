// `aisketch train`: the committed configurations load, and bad ones are refused with the field named
// and a non-zero exit before any work starts.
#include <gtest/gtest.h>

#include "apps/commands/train_config.hpp"
#include "apps/corpus/held_out_split.hpp"
#include "io/json_fields.hpp"
#include "tests/support/run_command.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;
using testing::run_aisketch;

TEST(TrainCommand, BadConfigurationsNameTheField) {
  const testing::ScratchDir dir("train-config");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"model": "gan"})", "model"},     {R"({"model": "eyebrow", "pairs": ["no/such/folder"]})", "pairs[0]"},
      {R"({"model": "eyebrow"})", "pairs"}, {R"({"model": "adain", "encoder": "no/such.safetensors"})", "encoder"},
      {R"([1, 2])", "JSON object"},         {R"({"model": )", "train.json"}};
  for (const auto& [json, named] : cases) {
    const std::string path = dir.write("train.json", json);
    const auto r = run_aisketch({"train", "--config", path, "--shared", dir.path().string()});
    EXPECT_EQ(r.exit_code, 2) << json << "\n" << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << json << "\n" << r.err;
  }
  EXPECT_EQ(run_aisketch({"train", "--config", (dir / "absent.json").string()}).exit_code, 2);
  EXPECT_EQ(run_aisketch({"train"}).exit_code, 2);
}

TEST(TrainCommand, TheCommittedConfigurationsLoad) {
  AISKETCH_REQUIRE_SHARED(shared);
  const std::string root = std::string(AISKETCH_TEST_SOURCE_DIR) + "/data/train/";
  const TrainConfig global = load_train_config(root + "global.json", shared);
  EXPECT_EQ(global.model, "adain");
  EXPECT_GT(global.adain.content_photos.size(), 400u);
  EXPECT_GT(global.adain.style_sketches.size(), 100u);
  EXPECT_TRUE(global.adain.paired.empty());
  EXPECT_EQ(global.adain.export_styles.size(), 3u);
  EXPECT_EQ(global.adain.weights.sparsity, 10.0);
  const TrainConfig brows = load_train_config(root + "eyebrow.json", shared);
  EXPECT_EQ(brows.model, "eyebrow");
  EXPECT_EQ(brows.eyebrow.pairs.size(), 311u);
  for (const char* v : {"base", "consistency", "global", "compositional"}) {
    const TrainConfig a = load_train_config(root + "ablations/" + v + ".json", shared);
    EXPECT_EQ(a.adain.steps, 1200) << v;
  }
  EXPECT_EQ(load_train_config(root + "ablations/base.json", shared).adain.weights.consistency, 0.0);
  EXPECT_EQ(load_train_config(root + "ablations/global.json", shared).adain.sparsity, SparsityKind::global);
}

// No held-out photo or sketch reaches any list a trainer reads, and the pairs are the rest of the
// paper's photos with a _final sketch, each beside its own photo.
TEST(TrainCommand, TheHeldOutQuarterIsInNoTrainingList) {
  AISKETCH_REQUIRE_SHARED(shared);
  const std::string root = std::string(AISKETCH_TEST_SOURCE_DIR) + "/data/train/";
  const HeldOutSplit split = HeldOutSplit::load(std::string(AISKETCH_TEST_SOURCE_DIR) + "/data/splits/aisketcher.json");
  for (const char* name : {"global.json", "paired.json", "paired_30.json", "paired_scratch.json", "ablations/base.json",
                           "ablations/compositional.json"}) {
    const AdainTrainingSettings s = load_train_config(root + name, shared).adain;
    std::size_t aisketcher_photos = 0;
    for (const auto& p : s.content_photos) {
      EXPECT_FALSE(split.held_out(p)) << name << ": " << p;
      aisketcher_photos += !aisketcher_key(p).empty();
    }
    EXPECT_EQ(aisketcher_photos, 98u - split.size()) << name;
    for (const auto& p : s.style_sketches) EXPECT_FALSE(split.held_out(p)) << name << ": " << p;
    for (const auto& st : s.export_styles)
      for (const auto& p : st.sketches) EXPECT_FALSE(split.held_out(p)) << name << ": " << p;
    for (const auto& [photo, sketch] : s.paired) {
      EXPECT_FALSE(split.held_out(photo) || split.held_out(sketch)) << name << ": " << photo;
      EXPECT_EQ(aisketcher_key(photo), aisketcher_key(sketch));
    }
  }
  const AdainTrainingSettings paired = load_train_config(root + "paired.json", shared).adain;
  EXPECT_EQ(paired.paired.size(), 80u - 20u);  // 40 + 40 photos with a _final sketch, 10 + 10 held out
  EXPECT_GT(paired.weights.paired, 0.0);
  EXPECT_EQ(paired.scale, 1.5);
  EXPECT_TRUE(fs::is_regular_file(paired.init_decoder)) << paired.init_decoder;
  EXPECT_TRUE(load_train_config(root + "paired_scratch.json", shared).adain.init_decoder.empty());
  // The committed decoder's run starts from the first fine-tune, kept as an ablation.
  const AdainTrainingSettings stronger = load_train_config(root + "paired_30.json", shared).adain;
  EXPECT_EQ(stronger.paired.size(), paired.paired.size());
  EXPECT_GT(stronger.weights.paired, paired.weights.paired);
  EXPECT_TRUE(fs::is_regular_file(stronger.init_decoder)) << stronger.init_decoder;
  // The validation decoder's run trains on the pairs outside the validation split only, and keeps
  // its late exports for averaging.
  const HeldOutSplit validation =
      HeldOutSplit::load(std::string(AISKETCH_TEST_SOURCE_DIR) + "/data/splits/aisketcher_validation.json");
  const AdainTrainingSettings tuned = load_train_config(root + "validation_paired_30.json", shared).adain;
  EXPECT_EQ(tuned.paired.size(), paired.paired.size() - 20u);
  for (const auto& [photo, sketch] : tuned.paired)
    EXPECT_FALSE(validation.held_out(photo) || validation.held_out(sketch)) << photo;
  for (const auto& p : tuned.content_photos) EXPECT_FALSE(validation.held_out(p)) << p;
  EXPECT_EQ(tuned.weights.paired, stronger.weights.paired);
  EXPECT_GT(tuned.keep_exports_from, 0);
  EXPECT_LE(tuned.keep_exports_from, tuned.steps);
}

}  // namespace
}  // namespace aisketch
