#ifndef CDSP_WEB_STUDIO_H_
#define CDSP_WEB_STUDIO_H_

// The studio: what cdsp_studio serves, as requests and responses, with no
// network in it (the program puts it behind an HTTP server). One input mesh
// (uploads replace it, parsed in memory), one solve at a time on a thread
// of its own, its progress for every client, a Stop that keeps the best
// shape, and the result as the viewer's data and as downloads. Nothing a
// client sends ever names a file: uploads and results stay in memory.
// docs/studio.md lists the API.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/solver/reconstruction.h"

namespace cdsp {

struct StudioLimits {
  std::size_t max_upload_bytes = 64u << 20;   ///< a mesh file
  std::size_t max_request_bytes = 16u << 20;  ///< any other request body
  double status_wait_seconds = 10;  ///< longest wait of GET /api/status
};

struct StudioRequest {
  std::string method;  ///< "GET", "POST"
  std::string path;    ///< "/api/solve"
  std::map<std::string, std::string> query;
  std::map<std::string, std::string> headers;  ///< names in lower case
  std::string body;
};

struct StudioResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  /// Set for downloads: the name the browser saves it under.
  std::string download_name;
};

class Studio {
 public:
  /// Serves `input` (called `name` in titles and reports), solved with
  /// `options` (its callbacks are the studio's own).
  Studio(Mesh input, std::string name, ReconstructionOptions options,
         StudioLimits limits = {});
  /// Stops a running solve at its next iteration and waits for it.
  ~Studio();
  Studio(const Studio&) = delete;
  Studio& operator=(const Studio&) = delete;

  /// Answers one request; never throws. Refusals are 4xx with
  /// {"error": message}.
  StudioResponse Handle(const StudioRequest& request);

  /// Ends the waits of the status requests and stops a running solve at
  /// its next iteration: the server is about to end.
  void Close();

  /// The JSON of a refusal, for answers the HTTP layer makes itself.
  static StudioResponse Refusal(int status, const std::string& message);

 private:
  struct Solve;
  StudioResponse Route(const StudioRequest& request);
  StudioResponse Upload(const StudioRequest& request);
  StudioResponse KeepResult();
  StudioResponse RemeshInput();
  StudioResponse ReplaceInput(std::shared_ptr<const Mesh> mesh,
                              const std::string& name);
  StudioResponse StartSolve(const StudioRequest& request);
  StudioResponse Status(const StudioRequest& request);
  StudioResponse Stop();
  StudioResponse Download(const std::string& file);
  StudioResponse InputData();
  StudioResponse ResultData();
  nlohmann::ordered_json StatusJson() const;  // with mutex_ held
  void Run(std::shared_ptr<Solve> solve);
  // With mutex_ held:
  void Changed();  // a new version for the long polls
  bool Running() const;
  bool HasResult() const;  // the last solve's result is there (done or stopped)
  StudioResponse Busy() const;  // the refusal while one runs

  const ReconstructionOptions options_;
  const StudioLimits limits_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::shared_ptr<const Mesh> input_;
  std::string name_;
  int generation_ = 0;            ///< counts inputs: uploads replace the mesh
  std::string input_json_;        ///< ViewerData of the input, made once
  std::shared_ptr<Solve> solve_;  ///< the running or the last solve
  int solves_ = 0;
  long version_ = 0;  ///< counts changes of the status
  bool closing_ = false;
  std::atomic<bool> stop_{false};
  std::thread worker_;
};

/// The edit table (curvature/edit_table.h) as the studio's form reads it:
/// every edit with its summary and parameters, every parameter with its
/// default (null for an infinite bound), accepted values and help.
nlohmann::ordered_json EditTableJson();

}  // namespace cdsp

#endif  // CDSP_WEB_STUDIO_H_
