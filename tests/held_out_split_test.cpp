// The held-out quarter (data/splits/aisketcher.json): the committed split is a quarter of each of
// the paper's three folders, a photo and all its sketches share one key, training lists lose
// exactly the held-out files, and malformed splits are refused naming the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "apps/corpus/held_out_split.hpp"
#include "io/json_fields.hpp"
#include "support/test_paths.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = "shared/corpus/aisketcher";

TEST(HeldOutSplit, TheCommittedSplitIsAQuarterOfEachFolder) {
  const HeldOutSplit split = HeldOutSplit::load(testing::data_dir() + "/splits/aisketcher.json");
  EXPECT_EQ(split.size(), 24u);  // of 98 photos: 10 of 40, 10 of 40, 4 of 18
  std::map<std::string, int> per_folder;
  for (const char* folder : {"with_preprocessing", "without_preprocessing", "three_styles"})
    for (int i = 1; i <= 40; ++i)
      for (const char* letter : {"a", "d", "n", "t"})
        per_folder[folder] +=
            split.held_out(kCorpus / folder / std::string(letter).append(std::to_string(i)).append(".jpg"));
  EXPECT_EQ(per_folder["with_preprocessing"], 10);
  EXPECT_EQ(per_folder["without_preprocessing"], 10);
  EXPECT_EQ(per_folder["three_styles"], 4);
}

// The validation split holds out the quarter and a fifth of the remaining pairs, one in four of each
// pair folder's photos from the second on, so that tuning on it never touches the held-out quarter.
TEST(HeldOutSplit, TheValidationSplitAddsAFifthOfThePairsToTheQuarter) {
  const HeldOutSplit quarter = HeldOutSplit::load(testing::data_dir() + "/splits/aisketcher.json");
  const HeldOutSplit validation = HeldOutSplit::load(testing::data_dir() + "/splits/aisketcher_validation.json");
  EXPECT_EQ(validation.size(), quarter.size() + 20u);
  int extra = 0;
  for (const char* folder : {"with_preprocessing", "without_preprocessing", "three_styles"})
    for (int i = 1; i <= 40; ++i)
      for (const char* letter : {"a", "d", "n", "t"}) {
        const fs::path photo = kCorpus / folder / std::string(letter).append(std::to_string(i)).append(".jpg");
        if (quarter.held_out(photo))
          EXPECT_TRUE(validation.held_out(photo)) << photo;
        else if (validation.held_out(photo)) {
          ++extra;
          EXPECT_NE(std::string(folder), "three_styles") << photo;  // only photos with the paper's _final sketch
        }
      }
  EXPECT_EQ(extra, 20);
  EXPECT_TRUE(validation.held_out(kCorpus / "with_preprocessing" / "a2_final.jpg"));
  EXPECT_FALSE(validation.held_out(kCorpus / "with_preprocessing" / "a3.jpg"));
}

TEST(HeldOutSplit, APhotoAndItsSketchesShareOneKey) {
  const HeldOutSplit split = HeldOutSplit::load(testing::data_dir() + "/splits/aisketcher.json");
  for (const char* f : {"a4.jpg", "a4_final.jpg"}) EXPECT_TRUE(split.held_out(kCorpus / "with_preprocessing" / f)) << f;
  for (const char* f : {"t4.jpg", "t4_1.jpg", "t4_2.jpg", "t4_3.jpg"})
    EXPECT_TRUE(split.held_out(kCorpus / "three_styles" / f)) << f;
  // Same names in another folder are other photos; other corpora are never held out.
  EXPECT_FALSE(split.held_out(kCorpus / "with_preprocessing" / "d4.jpg"));
  EXPECT_FALSE(split.held_out(kCorpus / "with_preprocessing" / "a40.jpg"));
  EXPECT_FALSE(split.held_out(kCorpus / "with_preprocessing" / "a44.jpg"));
  EXPECT_FALSE(split.held_out(fs::path("shared/corpus/cufs/AR/photos/a4.jpg")));
  EXPECT_EQ(aisketcher_key(kCorpus / "three_styles" / "t11_2.jpg"), "three_styles/t11");
  EXPECT_EQ(aisketcher_key("photos/a4.jpg"), "");
}

TEST(HeldOutSplit, TrainingKeepsExactlyTheOthersInOrder) {
  const HeldOutSplit split = HeldOutSplit::load(testing::data_dir() + "/splits/aisketcher.json");
  std::vector<fs::path> files;
  for (int i = 1; i <= 40; ++i) {
    files.push_back(kCorpus / "without_preprocessing" / std::string("d").append(std::to_string(i)).append(".jpg"));
    files.push_back(kCorpus / "without_preprocessing" /
                    std::string("d").append(std::to_string(i)).append("_final.jpg"));
  }
  files.push_back("shared/corpus/cufs/AR/photos/d4.jpg");
  const std::vector<fs::path> kept = split.training(files);
  ASSERT_EQ(kept.size(), files.size() - 20);
  for (const fs::path& p : kept) EXPECT_FALSE(split.held_out(p)) << p;
  for (std::size_t i = 1; i < kept.size(); ++i)
    EXPECT_LT(std::find(files.begin(), files.end(), kept[i - 1]), std::find(files.begin(), files.end(), kept[i]));
  EXPECT_EQ(kept.back(), files.back());
}

TEST(HeldOutSplit, MalformedSplitsNameTheField) {
  const testing::ScratchDir dir("split");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"([1])", "JSON object"},
      {R"({"held_out": []})", "held_out"},
      {R"({"held_out": ["a4"]})", "held_out[0]"},
      {R"({"held_out": ["with_preprocessing/a4", "elsewhere/a5"]})", "held_out[1]"},
      {R"({"held_out": ["with_preprocessing/a4_final"]})", "held_out[0]"},
      {R"({"held_out": ["three_styles/t4", "three_styles/t4"]})", "listed twice"},
      {R"({"held_out": )", "split.json"}};
  for (const auto& [json, named] : cases) {
    const std::string path = dir.write("split.json", json);
    try {
      HeldOutSplit::load(path);
      ADD_FAILURE() << json << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << json << ": " << e.what();
    }
  }
  EXPECT_THROW(HeldOutSplit::load(dir.path() / "absent.json"), ConfigError);
}

}  // namespace
}  // namespace aisketch
