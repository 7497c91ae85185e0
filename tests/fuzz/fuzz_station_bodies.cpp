// libFuzzer harness: any bytes as the station's request bodies. The JSON bodies of a choice and of a
// terminal's progress report, and an upload's time_budget field, go to the station's own readers; the same bytes go over loopback as a
// multipart/form-data upload (boundary from the first line) to an in-process httplib server whose
// handler takes the photo field the way the station's upload handler does (sniff, then decode).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>

#include "apps/station/request_bodies.hpp"
#include "core/input_error.hpp"
#include "io/image_file.hpp"
#include <httplib.h>

namespace {

struct LoopbackServer {
  httplib::Server server;
  std::thread thread;
  int port = 0;
  LoopbackServer() {
    server.set_payload_max_length(1u << 20);
    server.Post("/api/jobs", [](const httplib::Request& req, httplib::Response& res) {
      if (!req.is_multipart_form_data() || !req.has_file("photo")) {
        res.status = 400;
        return;
      }
      const std::string& bytes = req.get_file_value("photo").content;
      try {
        aisketch::sniff_image_header(bytes);
        (void)aisketch::decode_image_bytes(bytes, "upload", {1.0, true});
        res.status = 201;
      } catch (const aisketch::InputError&) {
        res.status = 415;
      }
    });
    port = server.bind_to_any_port("127.0.0.1");
    thread = std::thread([this] { server.listen_after_bind(); });
  }
  ~LoopbackServer() {
    server.stop();
    thread.join();
  }
};

}  // namespace

// scripts/fuzz builds this as libFuzzer's entry point; ctest's replay (FuzzRegressions) gives it a
// name of its own.
#ifndef AISKETCH_FUZZ_ENTRY
#define AISKETCH_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

extern "C" int AISKETCH_FUZZ_ENTRY(const uint8_t* data, std::size_t size) {
  const std::string body(reinterpret_cast<const char*>(data), size);
  try {
    (void)aisketch::choice_from_body(body, "");
  } catch (const std::invalid_argument&) {
  }
  try {
    (void)aisketch::progress_from_body(body);
  } catch (const std::invalid_argument&) {
  }
  try {
    const double b = aisketch::time_budget_from_field(body);
    if (!(b == 0 || (b >= aisketch::kMinTimeBudgetS && b <= aisketch::kMaxTimeBudgetS))) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  const std::size_t eol = body.find("\r\n");
  if (eol != std::string::npos && eol > 2 && eol <= 72 && body.compare(0, 2, "--") == 0) {
    static LoopbackServer loopback;
    httplib::Client client("127.0.0.1", loopback.port);
    client.set_read_timeout(5, 0);
    const std::string boundary = body.substr(2, eol - 2);
    (void)client.Post("/api/jobs", body, ("multipart/form-data; boundary=" + boundary).c_str());
  }
  return 0;
}
