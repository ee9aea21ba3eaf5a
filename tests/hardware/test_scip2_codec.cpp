#include <gtest/gtest.h>

#include <minder/hardware/codec/scip2.hpp>

namespace minder::hw {
namespace {

TEST(Scip2Codec, ChecksumVectors) {
  EXPECT_EQ(scip2::checksum("Hokuyo"), 'o');
  EXPECT_EQ(scip2::checksum("00"), 'P');
  EXPECT_EQ(scip2::checksum("99"), 'b');
  EXPECT_EQ(scip2::checksum("0E"), 'e');
  EXPECT_EQ(scip2::checksum("02"), 'R');
  EXPECT_EQ(scip2::checksum("10"), 'Q');
}

TEST(Scip2Codec, CharacterEncodingVectors) {
  EXPECT_EQ(scip2::encode(1234, 2), "CB");
  EXPECT_EQ(scip2::encode(5432, 3), "1Dh");
  EXPECT_EQ(scip2::encode(16000000, 4), "m2@0");
  EXPECT_EQ(scip2::decode("CB"), 1234U);
  EXPECT_EQ(scip2::decode("1Dh"), 5432U);
  EXPECT_EQ(scip2::decode("m2@0"), 16000000U);
  EXPECT_FALSE(scip2::decode("0\x7f"));
  EXPECT_FALSE(scip2::decode("/0"));
}

TEST(Scip2Codec, ParameterLinesAcceptBothChecksumConventions) {
  EXPECT_EQ(scip2::checked_payload("DMIN:20;4"), "DMIN:20");
  EXPECT_EQ(scip2::checked_payload("VEND:Hokuyo Automatic Co.,Ltd.;["), "VEND:Hokuyo Automatic Co.,Ltd.");
  const std::string with_semicolon = "DMIN:20;";
  EXPECT_EQ(scip2::checked_payload(with_semicolon + scip2::checksum(with_semicolon)), "DMIN:20;");
  EXPECT_FALSE(scip2::checked_payload("DMIN:20;5"));
}

TEST(Scip2Codec, CommandBuilders) {
  EXPECT_EQ(scip2::get_scan(374, 394, 1), "GD0374039401\n");
  EXPECT_EQ(scip2::continuous_scan(0, 29, 1, 0, 0), "MD0000002901000\n");
  EXPECT_EQ(scip2::get_scan(44, 725, 2, false), "GS0044072502\n");
}

TEST(Scip2Codec, DecodesTheWorkedGdExample) {
  const std::string block =
      "GD0374039401\n00P\n00?Xg\n0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GL0GLo\n";
  scip2::Framer f;
  const auto blocks = f.feed(block + "\n");
  ASSERT_EQ(blocks.size(), 1U);
  const auto r = scip2::parse_response(blocks[0]);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->echo, "GD0374039401");
  EXPECT_EQ(r->status, "00");
  const auto scan = scip2::decode_scan(*r, 3);
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->timestamp_ms, 1000U);
  ASSERT_EQ(scan->values.size(), 21U);
  for (const auto v : scan->values) EXPECT_EQ(v, 1500U);
}

TEST(Scip2Codec, ValuesSplitAcrossDataLinesAreJoined) {
  std::string data;
  for (int i = 0; i < 30; ++i) data += scip2::encode(2000 + static_cast<std::uint32_t>(i), 3);
  ASSERT_EQ(data.size(), 90U);
  const std::string block = "MD0000002901000\n99b\n" + scip2::with_sum("00?X") + "\n" +
                            scip2::with_sum(data.substr(0, 64)) + "\n" + scip2::with_sum(data.substr(64)) + "\n";
  const auto r = scip2::parse_response(block.substr(0, block.size() - 1));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, "99");
  const auto scan = scip2::decode_scan(*r, 3);
  ASSERT_TRUE(scan);
  ASSERT_EQ(scan->values.size(), 30U);
  EXPECT_EQ(scan->values[21], 2021U);  // the value straddling the two lines
  EXPECT_EQ(scan->values[29], 2029U);
}

TEST(Scip2Codec, RejectsBadSumsAndParsesFields) {
  EXPECT_FALSE(scip2::parse_response("GD0374039401\n00Q"));
  EXPECT_FALSE(scip2::parse_response("GD0374039401\n00P\n00?Xh"));
  // A one-character status followed by ';' passes the parameter-line sum rule but is no status.
  const std::string semicolon_status = std::string("GD\n0;") + scip2::checksum("0") + "\n";
  EXPECT_FALSE(scip2::parse_response(semicolon_status.substr(0, semicolon_status.size() - 1)));
  const auto pp = scip2::parse_response("PP\n00P\nDMIN:20;4\nDMAX:5600;_\nARES:1024;\\\nAFRT:384;6");
  ASSERT_TRUE(pp);
  const auto f = scip2::parse_fields(*pp);
  EXPECT_EQ(f.at("DMAX"), "5600");
  EXPECT_EQ(f.at("AFRT"), "384");
  const auto bm = scip2::parse_response("BM\n02R");
  ASSERT_TRUE(bm);
  EXPECT_EQ(bm->status, "02");
}

TEST(Scip2Codec, FramerDropsOversizedBlocksAndKeepsTheNext) {
  scip2::Framer f;
  const std::string huge(scip2::kMaxResponse + 10, 'A');
  auto out = f.feed(huge + "\n\nQT\n00P\n\n");
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0], "QT\n00P");
  EXPECT_GT(f.discarded(), scip2::kMaxResponse);
  // Lone LFs between blocks are ignored; blocks may arrive a byte at a time.
  std::vector<std::string> got;
  for (const char c : std::string("\nBM\n00P\n\n")) {
    auto b = f.feed(std::string(1, c));
    got.insert(got.end(), b.begin(), b.end());
  }
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0], "BM\n00P");
}

}  // namespace
}  // namespace minder::hw
