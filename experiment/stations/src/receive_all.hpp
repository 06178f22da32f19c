// Private to vl_stations: waits up to `timeout` for a socket to have messages, then hands each
// waiting multipart message's frames (as strings) to `on_message`, without blocking again.
//   vl::stations::detail::receive_all(router, std::chrono::milliseconds(5),
//       [&](const std::vector<std::string>& frames) { ... });
#pragma once
#include <chrono>
#include <iterator>
#include <string>
#include <vector>

#include <zmq.hpp>
#include <zmq_addon.hpp>

namespace vl::stations::detail {

template <class OnMessage>
void receive_all(zmq::socket_t& socket, std::chrono::milliseconds timeout, OnMessage&& on_message) {
  zmq::pollitem_t items[] = {{socket.handle(), 0, ZMQ_POLLIN, 0}};
  zmq::poll(items, 1, timeout);
  while (true) {
    std::vector<zmq::message_t> parts;
    if (!zmq::recv_multipart(socket, std::back_inserter(parts), zmq::recv_flags::dontwait)) return;
    std::vector<std::string> frames;
    for (const auto& p : parts) frames.push_back(p.to_string());
    on_message(frames);
  }
}

}  // namespace vl::stations::detail
