// RecordedGallery: a recording's gallery snapshots reach the model holder from their seqs on, the
// last one due when frames were skipped (minderd --replay is latest-frame-wins), each once.
#include <gtest/gtest.h>

#include <minder/server/replay/recorded_gallery.hpp>

namespace minder::server {
namespace {

using nlohmann::json;

TEST(RecordedGallery, StoresEachSnapshotFromItsSeqOnAlsoWhenFramesAreSkipped) {
  std::vector<GallerySnapshot> snapshots(3);
  snapshots[0].from_seq = 0;
  snapshots[1].from_seq = 4;
  snapshots[1].people = json::array({{{"id", 1}, {"name", "master"}, {"role", "master"}}});
  snapshots[2].from_seq = 6;
  snapshots[2].people = json::array({{{"id", 1}, {"name", "renamed"}, {"role", "master"}}});
  RecordedGallery gallery(snapshots);
  ASSERT_EQ(gallery.size(), 3u);
  core::recognize::ModelHolder models;
  const auto untouched = models.load();
  const auto people_of = [&] { return models.load()->people; };

  gallery.advance_to(0, models);
  EXPECT_NE(models.load(), untouched);
  EXPECT_TRUE(people_of().empty());
  const auto at_zero = models.load();
  gallery.advance_to(3, models);
  EXPECT_EQ(models.load(), at_zero);  // nothing new before seq 4
  gallery.advance_to(7, models);      // frames 4 to 6 skipped: the last snapshot due applies
  ASSERT_EQ(people_of().size(), 1u);
  EXPECT_EQ(people_of().at(1).name, "renamed");
  const auto at_seven = models.load();
  gallery.advance_to(9, models);
  EXPECT_EQ(models.load(), at_seven);  // stored once, so the processor sees no new model
}

TEST(RecordedGallery, StoresNothingWithoutSnapshots) {
  RecordedGallery gallery({});
  core::recognize::ModelHolder models;
  const auto untouched = models.load();
  gallery.advance_to(5, models);
  EXPECT_EQ(models.load(), untouched);
}

}  // namespace
}  // namespace minder::server
