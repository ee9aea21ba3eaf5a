#include "ws_session.hpp"

namespace minder::api {

template class WsSession<boost::beast::tcp_stream>;

}  // namespace minder::api
