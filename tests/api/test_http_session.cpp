// HttpSession over Beast's test stream: routing, keep-alive, limits, a slow link and injected
// I/O failures, with no socket and no perception.
#include "support/api_test_stream.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace minder::api::test_support {
namespace {

using nlohmann::json;

std::shared_ptr<Router> ping_router() {
  auto router = std::make_shared<Router>();
  router->add_sync(http::verb::get, "/api/v1/ping", Access::open,
                   [](const Request&) { return Response::json({{"pong", true}}); });
  router->add_sync(http::verb::get, "/api/v1/people/{id}", Access::open,
                   [](const Request& r) { return Response::json({{"id", r.params.at("id")}}); });
  router->add_sync(http::verb::post, "/api/v1/people", Access::write,
                   [](const Request&) { return Response::json({{"made", true}}, http::status::created); });
  router->accept_bodies(http::verb::post, "/api/v1/people", {"application/json"});
  router->set_access(AccessRules("write-token"));
  return router;
}

void write(TestStream& client, const std::string& bytes) { net::write(client, net::buffer(bytes)); }

TEST(HttpSession, RoutesRequestsAndKeepsTheConnectionAlive) {
  net::io_context ioc;
  auto context = session_context(ping_router());
  TestStream client = open_http_session(ioc, context);
  beast::flat_buffer buffer;

  write(client, get_request("/api/v1/ping") + get_request("/api/v1/people/ann%20b"));
  const auto ping = read_response(ioc, client, buffer);
  ASSERT_TRUE(ping);
  EXPECT_EQ(ping->result(), http::status::ok);
  EXPECT_EQ(json::parse(ping->body()), json({{"pong", true}}));
  const auto person = read_response(ioc, client, buffer);
  ASSERT_TRUE(person);
  EXPECT_EQ(json::parse(person->body())["id"], "ann b");  // path parameters are decoded
  EXPECT_TRUE(person->keep_alive());
  EXPECT_EQ(context->connections.load(), 1u);

  client.close();
  drain(ioc);
  EXPECT_EQ(context->connections.load(), 0u);
}

TEST(HttpSession, AnswersRoutingFailuresWithTheJsonErrorShape) {
  net::io_context ioc;
  auto context = session_context(ping_router());
  TestStream client = open_http_session(ioc, context);
  beast::flat_buffer buffer;

  write(client, get_request("/api/v1/nothing"));
  const auto missing = read_response(ioc, client, buffer);
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->result(), http::status::not_found);
  EXPECT_EQ(json::parse(missing->body())["error"]["code"], "not_found");

  write(client, "DELETE /api/v1/ping HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  const auto wrong_method = read_response(ioc, client, buffer);
  ASSERT_TRUE(wrong_method);
  EXPECT_EQ(wrong_method->result(), http::status::method_not_allowed);
  EXPECT_EQ((*wrong_method)[http::field::allow], "GET");

  // A write route without a token: 401 before the body is looked at.
  write(client, "POST /api/v1/people HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/plain\r\nContent-Length: 2\r\n\r\nhi");
  const auto unauthorized = read_response(ioc, client, buffer);
  ASSERT_TRUE(unauthorized);
  EXPECT_EQ(unauthorized->result(), http::status::unauthorized);

  const std::string post = "POST /api/v1/people HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer write-token\r\n";
  write(client, post + "Content-Type: text/plain\r\nContent-Length: 2\r\n\r\nhi");
  const auto wrong_type = read_response(ioc, client, buffer);
  ASSERT_TRUE(wrong_type);
  EXPECT_EQ(wrong_type->result(), http::status::unsupported_media_type);
  write(client, post + "Content-Type: application/json\r\nContent-Length: 2\r\n\r\n{}");
  const auto made = read_response(ioc, client, buffer);
  ASSERT_TRUE(made);
  EXPECT_EQ(made->result(), http::status::created);

  write(client, "GET /api/v1/ping HTTP/1.1\r\nHost: evil.example\r\n\r\n");
  const auto misdirected = read_response(ioc, client, buffer);
  ASSERT_TRUE(misdirected);
  EXPECT_EQ(misdirected->result(), http::status::misdirected_request);
  EXPECT_FALSE(misdirected->keep_alive());  // a refused Host ends the connection

  drain(ioc);
  EXPECT_EQ(context->connections.load(), 0u);
}

TEST(HttpSession, ABodyOverTheLimitIs413AndEndsTheConnection) {
  net::io_context ioc;
  ServerPolicy policy;
  policy.max_body_bytes = 16;
  auto context = session_context(ping_router(), policy);
  TestStream client = open_http_session(ioc, context);
  beast::flat_buffer buffer;

  write(client, "POST /api/v1/people HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                "Content-Length: 40\r\n\r\n" + std::string(40, ' '));
  const auto res = read_response(ioc, client, buffer);
  ASSERT_TRUE(res);
  EXPECT_EQ(res->result(), http::status::payload_too_large);
  EXPECT_EQ(json::parse(res->body())["error"]["code"], "payload_too_large");
  EXPECT_FALSE(res->keep_alive());
  drain(ioc);
  EXPECT_EQ(context->connections.load(), 0u);
}

// A peer on a slow link: the server end reads one byte and writes three at a time, so the
// request arrives in pieces and the reply leaves in many writes; it is the same exchange.
TEST(HttpSession, ASlowLinkGivesTheSameExchange) {
  net::io_context ioc;
  auto context = session_context(ping_router());
  TestStream client = open_http_session(ioc, context, nullptr, [](TestStream& server) {
    server.read_size(1);
    server.write_size(3);
  });
  beast::flat_buffer buffer;
  write(client, get_request("/api/v1/people/7", false));
  const auto res = read_response(ioc, client, buffer);
  ASSERT_TRUE(res);
  EXPECT_EQ(res->result(), http::status::ok);
  EXPECT_EQ(json::parse(res->body())["id"], "7");
  drain(ioc);
  EXPECT_EQ(context->connections.load(), 0u);  // Connection: close was honoured
}

// The session's n-th read or write fails, for every n until the exchange (two keep-alive
// requests) needs fewer operations than that. Each failure ends the session on its own — the
// client does not have to hang up — and the connection count returns to zero.
TEST(HttpSession, AnIoErrorOnAnyOperationEndsTheSessionCleanly) {
  const auto make_context = [] { return session_context(ping_router()); };
  const std::size_t completed_at = fail_each_operation_in_turn(
      make_context, [](net::io_context& ioc, const std::shared_ptr<ServerContext>& context, beast::test::fail_count& fails,
                       std::size_t n) {
        TestStream client = open_http_session(ioc, context, &fails);
        beast::flat_buffer buffer;
        write(client, get_request("/api/v1/ping") + get_request("/api/v1/people/1"));
        const auto first = read_response(ioc, client, buffer);
        const auto second = first ? read_response(ioc, client, buffer) : std::nullopt;
        const bool completed = second && second->result() == http::status::ok;
        if (!completed) {
          EXPECT_EQ(context->connections.load(), 0u) << "the session outlived a failure on operation " << n;
          EXPECT_TRUE(!first || first->result() == http::status::ok) << "operation " << n;
        }
        return completed;
      });
  EXPECT_GT(completed_at, 3u) << "0: no n let the exchange complete; 1 to 3: too few failures injected";
}

}  // namespace
}  // namespace minder::api::test_support
