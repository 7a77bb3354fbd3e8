// The live server's parts (live_server.h): a page's WebSocket session and
// the server that runs the simulation for them; live_session.cc holds the
// sessions' code, live_server.cc starts it all.
#pragma once

// clang-format off
// Boost 1.74's asio/awaitable.hpp uses std::exchange without <utility> (C++20).
#include <utility>
// clang-format on
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdio>
#include <deque>
#include <memory>
#include <set>

#include "interrupt.h"
#include "picture_of_world.h"
#include "viewer/live_protocol.h"
#include "viewer_adapter.h"
#include "world_session.h"

namespace sixmat::cli::live {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;
using error_code = boost::system::error_code;

constexpr std::size_t kMaxMessageBytes = 4096;  // WebSocket messages from a page
constexpr std::size_t kMaxSessions = 16;        // pages at once
constexpr std::size_t kMaxPending = 64;         // queued messages to one page before it is dropped
constexpr int kLoggedBadMessages = 20;          // per page; later ones are ignored silently
constexpr auto kSlice = std::chrono::milliseconds(25);
constexpr auto kFrameInterval = std::chrono::milliseconds(33);  // at most ~30 frames per second
// A write to a page that has not finished in this long means the page does
// not read: its socket is closed, so a dropped page never holds a socket.
constexpr auto kWriteTimeout = std::chrono::seconds(5);
// accept() failing (the process is out of descriptors): wait before the next
// try, longer each time up to the most, instead of spinning.
constexpr auto kAcceptBackoff = std::chrono::milliseconds(50);
constexpr auto kAcceptBackoffMost = std::chrono::seconds(1);

inline void note(const std::string& line) {
  std::fprintf(stderr, "sixmat serve: %s\n", line.c_str());
  std::fflush(stderr);
}

class Server;

// One page's WebSocket.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, Server& server, std::string peer, std::shared_ptr<std::size_t> open_count)
      : ws_(std::move(socket)), watchdog_(ws_.get_executor()), server_(server), peer_(std::move(peer)),
        open_count_(std::move(open_count)) {
    ++*open_count_;
  }
  ~Session() { --*open_count_; }
  void start(http::request<http::string_body> req);
  void send(std::shared_ptr<const std::string> message, bool binary);
  void close();
  const std::string& peer() const { return peer_; }
  /// Logs a refused message (the first kLoggedBadMessages of this page).
  void refused(const std::string& why);

 private:
  void read();
  void write();
  void finish_close();
  struct Out {
    std::shared_ptr<const std::string> data;
    bool binary;
  };
  void drop_socket();
  websocket::stream<beast::tcp_stream> ws_;
  asio::steady_timer watchdog_;  // the write under way must end by kWriteTimeout
  beast::flat_buffer buffer_;
  Server& server_;
  std::string peer_;
  std::shared_ptr<std::size_t> open_count_;  // the server's count of WebSocket sockets open
  std::deque<Out> queue_;                         // waiting to be written
  std::shared_ptr<const std::string> in_flight_;  // being written
  bool writing_ = false, open_ = false, closing_ = false;
  int bad_ = 0;
};

// The simulation and everything that serves it.
class Server {
 public:
  Server(asio::io_context& ioc, Simulation sim, const tcp::endpoint& at, bool loopback)
      : ioc_(ioc), acceptor_(ioc), timer_(ioc), accept_timer_(ioc), sim_(std::move(sim)), loopback_(loopback) {
    acceptor_.open(at.protocol());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(at);
    acceptor_.listen(asio::socket_base::max_listen_connections);
    viewer::ViewerData d = viz::viewer_data_of_world(sim_, viz::entities_title(sim_));
    d.live = true;
    viz::add_viewer_frame(d, sim_);
    page_ = std::make_shared<std::string>(viewer::viewer_page(d));
  }

  unsigned short port() const { return acceptor_.local_endpoint().port(); }
  long long speed = 1000;  // steps per second; 0 = as fast as it goes
  bool paused = false;
  std::int64_t pause_at = -1;  // --steps: pause there once per run from step 0 (-1: never)

  void start() {
    accept();
    last_tick_ = Clock::now();
    tick();
  }

  const std::string& page() const { return *page_; }
  bool host_allowed(std::string_view host) const;
  bool origin_allowed(std::string_view origin, std::string_view host) const {
    return origin.empty() || origin == "http://" + std::string(host);
  }
  /// The count of WebSocket sockets open, closing ones included: the cap holds for them.
  const std::shared_ptr<std::size_t>& websockets_open() const { return ws_open_; }
  bool join(const std::shared_ptr<Session>& s) {
    if (sessions_.size() >= kMaxSessions || *ws_open_ > kMaxSessions || stopping_) return false;
    sessions_.insert(s);
    s->send(status(), false);
    s->send(frame(), true);
    return true;
  }
  void leave(const std::shared_ptr<Session>& s) { sessions_.erase(s); }

  void command(std::string_view text, Session& from) {
    std::string why;
    const auto cmd = viewer::parse_live_command(text, &why);
    if (!cmd) {
      from.refused(why);
      return;
    }
    switch (cmd->kind) {
      case viewer::LiveCommand::Pause:
        paused = true;
        pending_steps_ = 0;  // steps asked for by `step N` stop too
        break;
      case viewer::LiveCommand::Play:
        if (failed_) {
          message_ = "the run failed: reset to start again";
        } else {
          paused = false;
          message_.clear();
        }
        break;
      case viewer::LiveCommand::Step:
        if (failed_) {
          message_ = "the run failed: reset to start again";
        } else {
          paused = true;
          pending_steps_ = std::min<long long>(pending_steps_ + cmd->count, 1'000'000);
        }
        break;
      case viewer::LiveCommand::Reset:
        reset();
        break;
      case viewer::LiveCommand::Speed:
        speed = cmd->speed;
        credit_ = 0;
        break;
    }
    broadcast(status(), false);
    if (cmd->kind == viewer::LiveCommand::Reset || cmd->kind == viewer::LiveCommand::Pause)
      send_frame();
  }

 private:
  void accept() {
    acceptor_.async_accept([this](error_code ec, tcp::socket socket) {
      if (stopping_) return;
      if (!ec) {
        accept_backoff_ = kAcceptBackoff;
        accept_failing_ = false;
        serve_http(std::move(socket));
        accept();
        return;
      }
      // Out of descriptors, say: the pending connection stays queued, so
      // accepting again at once would spin. Said once until one succeeds.
      if (!accept_failing_) note("accept: " + ec.message() + " (retrying; said once until a connection is accepted)");
      accept_failing_ = true;
      accept_timer_.expires_after(accept_backoff_);
      accept_backoff_ = std::min<Clock::duration>(2 * accept_backoff_, kAcceptBackoffMost);
      accept_timer_.async_wait([this](error_code wait) {
        if (!wait && !stopping_) accept();
      });
    });
  }

  void serve_http(tcp::socket socket);

  std::shared_ptr<const std::string> status() const {
    return std::make_shared<const std::string>(viewer::live_status_json(
        sim_.step_count(), static_cast<double>(sim_.step_count()) * sim_.time_step(), paused, speed,
        message_));
  }
  std::shared_ptr<const std::string> frame() const {
    return std::make_shared<const std::string>(viz::live_frame_of_world(sim_, paused));
  }
  void broadcast(const std::shared_ptr<const std::string>& m, bool binary) {
    for (const auto& s : std::vector<std::shared_ptr<Session>>(sessions_.begin(), sessions_.end()))
      s->send(m, binary);
  }
  void send_frame() {
    if (!sessions_.empty()) broadcast(frame(), true);
    sent_step_ = sim_.step_count();
    last_frame_ = Clock::now();
  }

  void reset() {
    try {
      sim_.restart();  // built once already: a failure here is a surprise
    } catch (const std::exception& e) {
      message_ = std::string("reset failed: ") + e.what();
      note(message_);
      return;
    }
    failed_ = false;
    limit_passed_ = false;
    pending_steps_ = 0;
    credit_ = 0;
    message_.clear();
    note("reset to step 0");
  }

  // One step; a failure pauses the run with the message shown on the page.
  bool step_once() {
    try {
      sim_.step();
      return true;
    } catch (const std::exception& e) {
      failed_ = true;
      paused = true;
      pending_steps_ = 0;
      message_ = std::string("runtime failure: ") + e.what();
      note(message_);
      broadcast(status(), false);
      return false;
    }
  }

  void advance() {
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last_tick_).count();
    last_tick_ = now;
    const auto until = now + kSlice;
    bool paused_now = false;
    auto at_limit = [&] {
      if (!limit_passed_ && pause_at >= 0 && sim_.step_count() >= pause_at) {
        paused = true;
        paused_now = true;
        limit_passed_ = true;  // play goes on beyond
        message_ =
            "paused at step " + std::to_string(sim_.step_count()) + " (the run's steps; play goes on)";
      }
      return paused;
    };
    while (pending_steps_ > 0 && !failed_) {
      if (!step_once()) break;
      --pending_steps_;
      if (Clock::now() >= until) break;
    }
    if (!paused && !failed_) {
      if (speed == 0) {
        do {
          if (!step_once() || at_limit()) break;
        } while (Clock::now() < until);
      } else {
        credit_ = std::min(credit_ + speed * dt, std::max(1.0, 0.1 * static_cast<double>(speed)));
        while (credit_ >= 1.0) {
          credit_ -= 1.0;
          if (!step_once() || at_limit()) break;
          if (Clock::now() >= until) {
            credit_ = 0;  // the machine is slower than the speed asked for
            break;
          }
        }
      }
    }
    if (paused_now) broadcast(status(), false);
    if (sim_.step_count() != sent_step_ && (Clock::now() - last_frame_ >= kFrameInterval || paused))
      send_frame();
  }

  void tick() {
    timer_.expires_after(paused && pending_steps_ == 0 ? std::chrono::milliseconds(20)
                                                       : std::chrono::milliseconds(4));
    timer_.async_wait([this](error_code ec) {
      if (ec || stopping_) return;
      if (interrupt_requested()) {
        stop();
        return;
      }
      advance();
      tick();
    });
  }

  void stop() {
    stopping_ = true;
    note("stopping at step " + std::to_string(sim_.step_count()));
    error_code ec;
    acceptor_.close(ec);
    accept_timer_.cancel();
    for (const auto& s : std::vector<std::shared_ptr<Session>>(sessions_.begin(), sessions_.end()))
      s->close();
    // Close frames get a moment to leave; then the loop ends whatever is left.
    timer_.expires_after(std::chrono::milliseconds(300));
    timer_.async_wait([this](error_code) { ioc_.stop(); });
  }

  asio::io_context& ioc_;
  tcp::acceptor acceptor_;
  asio::steady_timer timer_;
  asio::steady_timer accept_timer_;
  Clock::duration accept_backoff_ = kAcceptBackoff;
  bool accept_failing_ = false;
  Simulation sim_;
  bool loopback_;
  std::shared_ptr<const std::string> page_;
  std::set<std::shared_ptr<Session>> sessions_;
  std::shared_ptr<std::size_t> http_open_ =
      std::make_shared<std::size_t>(0);  // outlives the server
  std::shared_ptr<std::size_t> ws_open_ = std::make_shared<std::size_t>(0);  // likewise
  bool stopping_ = false, failed_ = false, limit_passed_ = false;
  long long pending_steps_ = 0;
  double credit_ = 0;
  std::string message_;
  std::int64_t sent_step_ = -1;
  Clock::time_point last_tick_, last_frame_;

  friend class HttpSession;
};

// One HTTP request: the page, or the upgrade to a Session.

}  // namespace sixmat::cli::live
