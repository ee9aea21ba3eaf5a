#include <minder/eval/load/http_call.hpp>

#include <boost/asio/io_context.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

namespace minder::eval::load {

namespace beast = boost::beast;
namespace http = beast::http;

HttpAnswer http_call(const boost::asio::ip::tcp::endpoint& ep, http::verb verb, const std::string& target,
                     const std::string& body, const std::string& content_type, std::chrono::seconds timeout) {
  boost::asio::io_context ioc;
  beast::tcp_stream s(ioc);
  s.expires_after(timeout);
  s.connect(ep);
  http::request<http::string_body> req{verb, target, 11};
  req.set(http::field::host, "127.0.0.1");
  if (!content_type.empty()) req.set(http::field::content_type, content_type);
  req.body() = body;
  req.prepare_payload();
  http::write(s, req);
  beast::flat_buffer b;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64 * 1024 * 1024);  // /metrics and the people list grow with the gallery
  http::read(s, b, parser);
  beast::error_code ignored;
  s.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_both, ignored);
  return {parser.get().result_int(), std::move(parser.get().body())};
}

}  // namespace minder::eval::load
