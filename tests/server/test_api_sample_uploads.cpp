// Enrolment uploads as multipart/form-data (several photos in one request, all or nothing)
// on a real server, beside the raw-body form test_api_people covers.
#include "support/app_fixture.hpp"
#include "support/http_client.hpp"
#include "support/people_client.hpp"

#include <gtest/gtest.h>

namespace {

using minder::test::create_person;
using minder::test::HttpClient;
using minder::test::jpeg_with_faces;
using minder::test::RunningApp;
using nlohmann::json;
namespace http = boost::beast::http;

const std::string kBoundary = "minder-test-7Hq2";
const std::string kMultipart = "multipart/form-data; boundary=" + kBoundary;

struct FilePart {
  std::string field = "image";
  std::string filename;
  std::string content_type = "image/jpeg";
  std::string bytes;
};

std::string form(const std::vector<FilePart>& parts) {
  std::string out;
  for (const auto& p : parts)
    out += "--" + kBoundary + "\r\nContent-Disposition: form-data; name=\"" + p.field + "\"; filename=\"" + p.filename +
           "\"\r\nContent-Type: " + p.content_type + "\r\n\r\n" + p.bytes + "\r\n";
  return out + "--" + kBoundary + "--\r\n";
}

class SampleUploads : public ::testing::Test {
 protected:
  RunningApp app_{json::object()};
  HttpClient c_{app_.port()};
  std::int64_t id_ = create_person(c_, "Ada");
  std::string samples_ = "/api/v1/people/" + std::to_string(id_) + "/samples";

  std::size_t stored() { return c_.get(samples_).json()["samples"].size(); }
  minder::test::HttpResult post(const std::string& body, const std::string& type = kMultipart) {
    return c_.request(http::verb::post, samples_, body, type);
  }
};

}  // namespace

TEST_F(SampleUploads, EveryFileOfTheFieldBecomesOneSample) {
  const std::string first = jpeg_with_faces(1), second = jpeg_with_faces(1) + std::string(3, '\0');
  const auto r = post(form({{"image", "a.jpg", "image/jpeg", first}, {"image", "b.jpg", "image/jpeg", second}}));
  ASSERT_EQ(r.status, 201u) << r.body;
  const auto list = r.json()["samples"];
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(stored(), 2u);
  // The originals are kept byte for byte, in order.
  EXPECT_EQ(c_.get(samples_ + "/" + std::to_string(list[0]["id"].get<int>()) + "/image").body, first);
  EXPECT_EQ(c_.get(samples_ + "/" + std::to_string(list[1]["id"].get<int>()) + "/image").body, second);
}

TEST_F(SampleUploads, OneBadPhotoRejectsTheWholeRequestSayingWhich) {
  const auto r = post(form({{"image", "good.jpg", "image/jpeg", jpeg_with_faces(1)},
                            {"image", "empty.jpg", "image/jpeg", jpeg_with_faces(0)}}));
  EXPECT_EQ(r.status, 422u);
  EXPECT_EQ(r.json()["error"]["code"], "no_face");
  EXPECT_NE(r.json()["error"]["message"].get<std::string>().find("image 2 (empty.jpg)"), std::string::npos) << r.body;
  EXPECT_EQ(stored(), 0u);
}

TEST_F(SampleUploads, MalformedFormsAreRefusedAndStoreNothing) {
  const std::string good = form({{"image", "a.jpg", "image/jpeg", jpeg_with_faces(1)}});
  const auto unclosed = post(good.substr(0, good.size() - (kBoundary.size() + 6)));
  EXPECT_EQ(unclosed.status, 400u);
  EXPECT_EQ(unclosed.json()["error"]["code"], "bad_multipart");
  EXPECT_EQ(post(good, "multipart/form-data").status, 400u);  // no boundary
  const auto other_field = post(form({{"photo", "a.jpg", "image/jpeg", jpeg_with_faces(1)}}));
  EXPECT_EQ(other_field.status, 400u);
  EXPECT_EQ(other_field.json()["error"]["field"], "photo");
  EXPECT_EQ(post(form({{"image", "a.txt", "text/plain", "hello"}})).status, 415u);
  EXPECT_EQ(post(form({{"image", "a.jpg", "image/jpeg", ""}})).status, 400u);
  EXPECT_EQ(post(good, "multipart/mixed; boundary=" + kBoundary).status, 415u);
  EXPECT_EQ(post(form(std::vector<FilePart>(21, {"image", "a.jpg", "image/jpeg", "x"}))).status, 413u);
  EXPECT_EQ(c_.request(http::verb::post, "/api/v1/people/999/samples", good, kMultipart).status, 404u);
  EXPECT_EQ(stored(), 0u);
}
