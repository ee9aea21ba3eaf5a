#include "http_session.hpp"

namespace minder::api {

template class HttpSession<beast::tcp_stream>;

}  // namespace minder::api
