// cdsp_studio: edit a mesh's curvatures in the browser.
//
//   cdsp_studio --input=MESH [--port=8080] [--listen=127.0.0.1]
//               [solver flags]
//
// Serves the studio (web/studio.h) on http://127.0.0.1:PORT/: pick an edit
// from the edit table, brush a region and fixed vertices on the surface,
// run the reconstruction and watch σ per outer iteration come in, stop it,
// look at the result and download it. Only this machine can connect unless
// --listen names another address. Ctrl-C ends the server (a running solve
// stops at its next iteration).
#include <gflags/gflags.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "cdsp/io/mesh_io.h"
#include "cdsp/web/studio.h"
#include "cli/program_support.h"
#include "cli/solver_flags.h"

// Last: <resolv.h>, which it includes, defines _res, a name Eigen's
// headers use.
#include <httplib.h>

DEFINE_string(input, "", "Mesh to start with (.obj, .off, .ply, .stl).");
DEFINE_int32(port, 8080, "Port to serve on (0: any free port, printed).");
DEFINE_string(listen, "127.0.0.1",
              "Address to serve on. The default lets only this machine "
              "connect; 0.0.0.0 lets every network reach the studio.");
DEFINE_int32(max_upload_mb, 64, "Largest mesh file a client may upload, MB.");

namespace cdsp {
namespace {

bool Loopback(const std::string& address) {
  return address == "127.0.0.1" || address == "::1" || address == "localhost";
}

// A loopback server answers only requests addressed to this machine by
// name, so that a web page elsewhere cannot reach it through a domain that
// resolves to 127.0.0.1.
bool HostAllowed(const httplib::Request& request) {
  std::string host = request.get_header_value("Host");
  if (host.empty()) return false;
  if (host.front() == '[') {
    host = host.substr(0, host.find(']') + 1);
  } else {
    host = host.substr(0, host.find(':'));
  }
  return host == "127.0.0.1" || host == "localhost" || host == "[::1]";
}

StudioRequest ToStudio(const httplib::Request& request) {
  StudioRequest r{request.method, request.path, {}, {}, request.body};
  for (const auto& [key, value] : request.params) r.query[key] = value;
  for (const auto& [key, value] : request.headers) {
    std::string name = key;
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    r.headers[name] = value;
  }
  return r;
}

void Answer(const StudioResponse& answer, httplib::Response& response) {
  response.status = answer.status;
  response.set_content(answer.body, answer.content_type);
  response.set_header("Cache-Control", "no-store");
  response.set_header("X-Content-Type-Options", "nosniff");
  if (!answer.download_name.empty())
    response.set_header("Content-Disposition", "attachment; filename=\"" +
                                                   answer.download_name + "\"");
}

void Configure(httplib::Server& server, Studio& studio, bool check_host,
               std::size_t max_upload_bytes) {
  server.set_payload_max_length(max_upload_bytes);
  server.set_read_timeout(30);
  server.set_pre_routing_handler([check_host](const httplib::Request& request,
                                              httplib::Response& response) {
    if (!check_host || HostAllowed(request))
      return httplib::Server::HandlerResponse::Unhandled;
    Answer(Studio::Refusal(403,
                           "the studio answers only requests to "
                           "127.0.0.1 or localhost"),
           response);
    return httplib::Server::HandlerResponse::Handled;
  });
  const auto handle = [&studio](const httplib::Request& request,
                                httplib::Response& response) {
    Answer(studio.Handle(ToStudio(request)), response);
  };
  server.Get(".*", handle);
  server.Post(".*", handle);
  server.Put(".*", handle);
  server.Delete(".*", handle);
  // What the HTTP layer refuses itself (a body over the limit, a request it
  // cannot parse) gets a message too.
  server.set_error_handler([max_upload_bytes](const httplib::Request& request,
                                              httplib::Response& response) {
    if (!response.body.empty()) return;
    std::string message = "the request could not be read (HTTP " +
                          std::to_string(response.status) + ")";
    if (response.status == 413)
      message = request.get_header_value("Content-Type") ==
                        "application/x-www-form-urlencoded"
                    ? "a form-encoded body is limited to 8 kB; send the file "
                      "as application/octet-stream"
                    : "the request is larger than the limit of " +
                          std::to_string(max_upload_bytes >> 20) + " MB";
    Answer(Studio::Refusal(response.status, message), response);
  });
}

int Serve() {
  if (FLAGS_input.empty()) {
    std::fprintf(stderr, "cdsp_studio: error: --input=MESH is required\n");
    return program::kExitUsage;
  }
  if (FLAGS_port < 0 || FLAGS_port > 65535 || FLAGS_max_upload_mb < 1) {
    std::fprintf(stderr,
                 "cdsp_studio: error: --port must be 0 to 65535 and "
                 "--max_upload_mb at least 1\n");
    return program::kExitUsage;
  }
  StudioLimits limits;
  limits.max_upload_bytes = static_cast<std::size_t>(FLAGS_max_upload_mb) << 20;
  Studio studio(ReadMesh(FLAGS_input), program::FileStem(FLAGS_input),
                program::SolverOptionsFromFlags(), limits);
  httplib::Server server;
  Configure(server, studio, Loopback(FLAGS_listen), limits.max_upload_bytes);
  const int port =
      FLAGS_port == 0
          ? server.bind_to_any_port(FLAGS_listen)
          : (server.bind_to_port(FLAGS_listen, FLAGS_port) ? FLAGS_port : -1);
  if (port < 0) {
    std::fprintf(stderr,
                 "cdsp_studio: error: cannot listen on %s:%d (the port is in "
                 "use, or the address is not this machine's; --port=0 takes "
                 "a free port)\n",
                 FLAGS_listen.c_str(), FLAGS_port);
    return program::kExitFileSystem;
  }
  const std::string host = FLAGS_listen.find(':') == std::string::npos
                               ? FLAGS_listen
                               : "[" + FLAGS_listen + "]";
  std::printf("cdsp_studio: serving %s on http://%s:%d/ (Ctrl-C ends)\n",
              FLAGS_input.c_str(), host.c_str(), port);
  std::fflush(stdout);
  std::atomic<bool> done{false};
  std::thread watcher([&] {
    while (!done && !program::interrupts::Interrupted())
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    studio.Close();  // no request waits for a status change any more
    server.stop();
  });
  server.listen_after_bind();
  done = true;
  watcher.join();
  return program::interrupts::Interrupted() ? program::interrupts::ExitCode()
                                            : program::kExitOk;
}

}  // namespace
}  // namespace cdsp

int main(int argc, char** argv) {
  cdsp::program::UsePassiveOpenMpWaiting(argv);
  cdsp::program::ParseCommandLine(
      "Serves the studio: edit a mesh's curvatures in the browser.\nUsage: "
      "cdsp_studio --input=MESH [--port=8080] [--listen=127.0.0.1] [solver "
      "flags]",
      &argc, &argv);
  cdsp::program::interrupts::Install("cdsp_studio", 3);
  return cdsp::program::RunProgram("cdsp_studio", cdsp::Serve);
}
