// A page's WebSocket (Session) and the HTTP requests before it (HttpSession).
#include "live_server_parts.h"

namespace sixmat::cli::live {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, Server& server, std::string peer)
      : stream_(std::move(socket)),
        server_(server),
        peer_(std::move(peer)),
        open_count_(server.http_open_) {
    ++*open_count_;
  }
  ~HttpSession() { --*open_count_; }

  void start() {
    parser_.emplace();
    parser_->header_limit(8 * 1024);
    parser_->body_limit(1024);
    stream_.expires_after(std::chrono::seconds(10));
    http::async_read(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(error_code ec) {
    if (ec) {
      if (ec == http::error::end_of_stream || ec == beast::error::timeout) return;
      note("ignored a request from " + peer_ + ": " + ec.message());
      http::request<http::string_body> none;
      none.version(11);
      const bool too_big = ec == http::error::header_limit || ec == http::error::body_limit ||
                           ec == http::error::buffer_overflow;
      return respond(
          none, too_big ? http::status::request_header_fields_too_large : http::status::bad_request,
          too_big ? "request too large\n" : "bad request\n", "text/plain");
    }
    http::request<http::string_body> req = parser_->release();
    const std::string host(req[http::field::host]);
    if (!server_.host_allowed(host)) {
      note("refused a request from " + peer_ + " for host \"" + viewer::printable(host) + "\"");
      return respond(req, http::status::forbidden, "this server answers to localhost only\n",
                     "text/plain");
    }
    const std::string target(req.target());
    if (websocket::is_upgrade(req)) {
      if (target != "/ws")
        return respond(req, http::status::not_found, "not found\n", "text/plain");
      const std::string origin(req[http::field::origin]);
      if (!server_.origin_allowed(origin, host)) {
        note("refused a WebSocket from " + peer_ + " with origin \"" + viewer::printable(origin) +
             "\"");
        return respond(req, http::status::forbidden, "cross-origin WebSocket refused\n",
                       "text/plain");
      }
      stream_.expires_never();
      std::make_shared<Session>(stream_.release_socket(), server_, peer_, server_.websockets_open())->start(std::move(req));
      return;
    }
    if (req.method() != http::verb::get)
      return respond(req, http::status::method_not_allowed, "only GET\n", "text/plain");
    if (target == "/" || target == "/index.html")
      return respond(req, http::status::ok, server_.page(), "text/html; charset=utf-8");
    if (target == "/favicon.ico") return respond(req, http::status::no_content, "", "image/x-icon");
    return respond(req, http::status::not_found, "not found\n", "text/plain");
  }

  void respond(const http::request<http::string_body>& req, http::status status,
               const std::string& body, const char* type) {
    auto res = std::make_shared<http::response<http::string_body>>(status, req.version());
    res->set(http::field::server, "sixmat");
    res->set(http::field::content_type, type);
    res->set(http::field::cache_control, "no-store");
    res->set("X-Content-Type-Options", "nosniff");
    res->set("Referrer-Policy", "no-referrer");
    res->keep_alive(false);
    res->body() = body;
    res->prepare_payload();
    stream_.expires_after(std::chrono::seconds(60));
    http::async_write(stream_, *res, [self = shared_from_this(), res](error_code, std::size_t) {
      error_code ignored;
      self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    });
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  Server& server_;
  std::string peer_;
  std::shared_ptr<std::size_t> open_count_;
};

void Server::serve_http(tcp::socket socket) {
  error_code ec;
  const tcp::endpoint remote = socket.remote_endpoint(ec);
  const std::string peer =
      ec ? "?" : remote.address().to_string() + ":" + std::to_string(remote.port());
  if (*http_open_ >= 64) {
    note("refused a connection from " + peer + ": too many open");
    socket.close(ec);
    return;
  }
  std::make_shared<HttpSession>(std::move(socket), *this, peer)->start();
}

bool Server::host_allowed(std::string_view host) const {
  if (!loopback_) return true;
  // Only names of this machine: a page elsewhere cannot reach us by DNS rebinding.
  std::string_view name = host;
  if (!name.empty() && name.front() == '[') {
    const auto end = name.find(']');
    if (end == std::string_view::npos) return false;
    const std::string_view rest = name.substr(end + 1);
    if (!rest.empty() && rest.front() != ':') return false;
    name = name.substr(0, end + 1);
  } else if (const auto colon = name.find(':'); colon != std::string_view::npos) {
    name = name.substr(0, colon);
  }
  return name == "localhost" || name == "127.0.0.1" || name == "[::1]";
}

void Session::start(http::request<http::string_body> req) {
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& res) { res.set(http::field::server, "sixmat"); }));
  ws_.read_message_max(kMaxMessageBytes);
  ws_.async_accept(req, [self = shared_from_this()](error_code ec) {
    if (ec) {
      note("WebSocket from " + self->peer_ + " failed: " + ec.message());
      return;
    }
    self->open_ = true;
    if (!self->server_.join(self)) {
      note("refused a WebSocket from " + self->peer_ + ": " + std::to_string(kMaxSessions) +
           " pages are open");
      self->close();
      return;
    }
    note("page connected from " + self->peer_);
    self->read();
  });
}

void Session::read() {
  ws_.async_read(buffer_, [self = shared_from_this()](error_code ec, std::size_t) {
    if (ec) {
      if (ec != websocket::error::closed && ec != asio::error::operation_aborted &&
          ec != asio::error::eof)
        note("page " + self->peer_ + " dropped: " + ec.message());
      else if (!self->closing_)
        note("page " + self->peer_ + " left");
      self->open_ = false;
      self->server_.leave(self);
      return;
    }
    const std::string text = beast::buffers_to_string(self->buffer_.data());
    self->buffer_.consume(self->buffer_.size());
    if (!self->ws_.got_text())
      self->refused("binary message of " + std::to_string(text.size()) + " bytes");
    else
      self->server_.command(text, *self);
    self->read();
  });
}

void Session::refused(const std::string& why) {
  ++bad_;
  if (bad_ <= kLoggedBadMessages) note("ignored a message from " + peer_ + ": " + why);
  if (bad_ == kLoggedBadMessages)
    note("further bad messages from " + peer_ + " are ignored without a line");
}

void Session::send(std::shared_ptr<const std::string> message, bool binary) {
  if (!open_ || closing_) return;
  // A frame not yet on its way is replaced by a newer one: a slow page skips frames.
  if (binary && !queue_.empty() && queue_.back().binary) {
    queue_.back().data = std::move(message);
  } else {
    if (queue_.size() >= kMaxPending) {
      note("page " + peer_ + " reads too slowly; closing it");
      close();
      return;
    }
    queue_.push_back({std::move(message), binary});
  }
  write();
}

void Session::write() {
  if (writing_ || queue_.empty() || !open_) return;
  writing_ = true;
  // The message on its way is held here until its write completes, whatever
  // happens to the queue meanwhile.
  in_flight_ = std::move(queue_.front().data);
  ws_.binary(queue_.front().binary);
  queue_.pop_front();
  watchdog_.expires_after(kWriteTimeout);
  watchdog_.async_wait([self = shared_from_this()](error_code ec) {
    if (ec || !self->writing_) return;  // the write ended in time
    note("page " + self->peer_ + " has not read for " + std::to_string(kWriteTimeout.count()) +
         " s; closing its socket");
    self->drop_socket();
  });
  ws_.async_write(asio::buffer(*in_flight_),
                  [self = shared_from_this()](error_code ec, std::size_t) {
                    self->watchdog_.cancel();
                    self->writing_ = false;
                    self->in_flight_.reset();
                    if (ec) {
                      self->open_ = false;
                      self->server_.leave(self);
                      return;
                    }
                    if (self->closing_) return self->finish_close();
                    self->write();
                  });
}

void Session::close() {
  if (closing_) return;
  closing_ = true;
  queue_.clear();
  server_.leave(shared_from_this());
  if (!writing_) finish_close();  // else the write under way calls it (one write at a time)
}

void Session::drop_socket() {
  // The pending write ends with operation_aborted, and the read with it: the
  // session lets go of the server and its socket is gone.
  open_ = false;
  server_.leave(shared_from_this());
  error_code ec;
  beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
  beast::get_lowest_layer(ws_).socket().close(ec);
}

void Session::finish_close() {
  if (!open_) return;
  // A page that reads nothing never answers the close either.
  watchdog_.expires_after(kWriteTimeout);
  watchdog_.async_wait([self = shared_from_this()](error_code ec) {
    if (!ec && self->open_) self->drop_socket();
  });
  ws_.async_close(websocket::close_code::going_away,
                  [self = shared_from_this()](error_code) {
                    self->open_ = false;
                    self->watchdog_.cancel();
                  });
}

}  // namespace sixmat::cli::live
