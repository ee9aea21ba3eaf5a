// How a driver gets a port: a factory it calls on every (re)connect attempt, so production opens a
// serial device and tests hand in a pty or a fake. Failure is a value (the error code), reported in
// the link state and retried with backoff.
#pragma once

#include <functional>
#include <memory>

#include <boost/asio/any_io_executor.hpp>
#include <boost/system/error_code.hpp>

namespace minder::hw {

class BytePort;

using PortOpener = std::function<std::unique_ptr<BytePort>(const boost::asio::any_io_executor& executor,
                                                           boost::system::error_code& ec)>;

}  // namespace minder::hw
