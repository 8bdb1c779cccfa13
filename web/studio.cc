#include "cdsp/web/studio.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>

#include "cdsp/cgal/isotropic_remeshing.h"
#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_topology.h"
#include "cdsp/curvature/edit_table.h"
#include "cdsp/curvature/regions.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/solver/edit_spec.h"
#include "cdsp/solver/report_json.h"
#include "cdsp/web/viewer_page.h"

namespace cdsp {

struct Studio::Solve {
  int id = 0;
  std::shared_ptr<const Mesh> mesh;
  std::string name;                // the input's
  nlohmann::ordered_json request;  // as the client sent it
  MultiScaleTargets targets;
  std::vector<bool> fixed, region;
  // Progress, under the studio's mutex.
  std::string state = "running";  // running, done, stopped, failed
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  int lm_iterations = 0;
  double seconds = 0, seconds_left = -1;
  std::string message;
  // The result, once state is done or stopped.
  Mesh result;
  std::string report_json, viewer_json, page_html;
};

namespace {

constexpr const char* kResultFiles[] = {"result.ply", "result.obj",
                                        "result.off", "result.stl"};

// A plain file name with a mesh extension: no folder, nothing hidden.
void CheckUploadName(const std::string& name) {
  if (name.empty())
    throw InvalidInputError(
        "the upload needs its file name (?name=mesh.off): its extension "
        "gives the format");
  if (name.find_first_of("/\\") != std::string::npos || name[0] == '.' ||
      name.size() > 255)
    throw InvalidInputError(
        "the file name must be a plain name, not a path: '" + name + "'");
  MeshFormatFromPath(name);  // throws IoError naming the extensions
}

std::vector<bool> VertexFlags(const nlohmann::json& ids, int vertices,
                              const std::string& key) {
  std::vector<bool> flags(vertices, false);
  if (ids.is_null()) return flags;
  if (!ids.is_array())
    throw InvalidInputError("'" + key + "' must be a list of vertex ids");
  for (const nlohmann::json& id : ids) {
    if (!id.is_number_integer() || id.get<long long>() < 0 ||
        id.get<long long>() >= vertices)
      throw InvalidInputError("'" + key + "': " + id.dump() +
                              " is not a vertex id (the mesh has " +
                              std::to_string(vertices) + " vertices)");
    flags[id.get<int>()] = true;
  }
  return flags;
}

// The request as an edit spec (solver/edit_spec.h) of one scale and one
// edit: "op", "which" and the edit's parameters, "scale", "region" (vertex
// ids) and "fixed" (vertex ids, which the spec does not carry).
nlohmann::json SpecOfRequest(const nlohmann::json& request) {
  if (!request.is_object())
    throw InvalidInputError("the request must be a JSON object");
  nlohmann::json edit = nlohmann::json::object();
  double scale = 0;
  for (const auto& [key, value] : request.items()) {
    if (key == "scale") {
      if (!value.is_number())
        throw InvalidInputError("'scale' must be a number");
      scale = value.get<double>();
    } else if (key == "region") {
      if (!value.is_null() && !value.empty())
        edit["region"] = {{"vertices", value}};
    } else if (key != "fixed") {
      edit[key] = value;
    }
  }
  if (!edit.contains("op")) throw InvalidInputError("the request has no 'op'");
  return {{"scales", {{{"scale", scale}, {"edits", {edit}}}}}};
}

// "64 MB", "512 kB".
std::string SizeText(std::size_t bytes) {
  return bytes >= (1u << 20) ? std::to_string(bytes >> 20) + " MB"
                             : std::to_string(bytes >> 10) + " kB";
}

std::string Stem(const std::string& name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

}  // namespace

nlohmann::ordered_json EditTableJson() {
  nlohmann::ordered_json edits = nlohmann::ordered_json::array();
  for (const EditDefinition& edit : EditDefinitions())
    edits.push_back({{"name", edit.name},
                     {"summary", edit.summary},
                     {"parameters", edit.parameters}});
  nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
  for (const EditParameter& p : EditParameters())
    parameters[p.name] = {
        {"default", std::isfinite(p.default_value)
                        ? nlohmann::ordered_json(p.default_value)
                        : nlohmann::ordered_json()},
        {"accepts", EditValueKindText(p.kind)},
        {"integer", p.kind == EditValueKind::kCount},
        {"help", p.help}};
  nlohmann::ordered_json which = nlohmann::ordered_json::array();
  for (const auto& [value, name] : EnumNames<Which>::kTable)
    which.push_back(name);
  return {{"edits", edits},
          {"parameters", parameters},
          {"which", which},
          {"which_default", NameOf(EditRequest().which)}};
}

StudioResponse Studio::Refusal(int status, const std::string& message) {
  return {status, "application/json",
          nlohmann::json({{"error", message}}).dump(), ""};
}

Studio::Studio(Mesh input, std::string name, ReconstructionOptions options,
               StudioLimits limits)
    : options_(std::move(options)),
      limits_(limits),
      input_(std::make_shared<const Mesh>(std::move(input))),
      name_(std::move(name)) {
  nlohmann::ordered_json data =
      ViewerData(InputViewerPage(name_, *input_, options_));
  data["generation"] = generation_;
  input_json_ = data.dump();
}

void Studio::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  closing_ = true;
  stop_ = true;
  changed_.notify_all();
}

Studio::~Studio() {
  stop_ = true;
  if (worker_.joinable()) worker_.join();
}

StudioResponse Studio::Handle(const StudioRequest& request) {
  try {
    return Route(request);
  } catch (const nlohmann::json::exception& e) {
    return Refusal(400, std::string("malformed request: ") + e.what());
  } catch (const InvalidInputError& e) {
    return Refusal(400, e.what());
  } catch (const Error& e) {
    return Refusal(422, e.what());
  } catch (const std::exception& e) {
    return Refusal(500, e.what());
  }
}

StudioResponse Studio::Route(const StudioRequest& r) {
  const bool get = r.method == "GET", post = r.method == "POST";
  if (post && r.headers.count("x-cdsp") == 0)
    return Refusal(403,
                   "a POST needs the header X-Cdsp (the studio's page sends "
                   "it; other sites' pages cannot)");
  if (post && r.path != "/api/input" &&
      r.body.size() > limits_.max_request_bytes)
    return Refusal(413, "the request is larger than the limit of " +
                            SizeText(limits_.max_request_bytes));
  if (get && r.path == "/")
    return {200, "text/html; charset=utf-8", StudioHtml(), ""};
  if (get && r.path == "/api/edits")
    return {200, "application/json", EditTableJson().dump(), ""};
  if (get && r.path == "/api/input") return InputData();
  if (get && r.path == "/api/status") return Status(r);
  if (get && r.path == "/api/result") return ResultData();
  if (get && r.path.rfind("/download/", 0) == 0)
    return Download(r.path.substr(10));
  if (post && r.path == "/api/input") return Upload(r);
  if (post && r.path == "/api/solve") return StartSolve(r);
  if (post && r.path == "/api/stop") return Stop();
  if (post && r.path == "/api/keep") return KeepResult();
  if (post && r.path == "/api/remesh") return RemeshInput();
  if (!get && !post)
    return Refusal(405, "the studio answers GET and POST only");
  return Refusal(404, "no such page: " + r.path);
}

StudioResponse Studio::InputData() {
  std::lock_guard<std::mutex> lock(mutex_);
  return {200, "application/json", input_json_, ""};
}

StudioResponse Studio::Upload(const StudioRequest& r) {
  if (r.body.size() > limits_.max_upload_bytes)
    return Refusal(413, "the upload is " + std::to_string(r.body.size()) +
                            " bytes, more than the limit of " +
                            SizeText(limits_.max_upload_bytes));
  const auto name = r.query.find("name");
  CheckUploadName(name == r.query.end() ? "" : name->second);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (Running()) return Busy();  // before parsing what would be refused
  }
  return ReplaceInput(
      std::make_shared<const Mesh>(ParseMesh(name->second, r.body)),
      Stem(name->second));
}

StudioResponse Studio::KeepResult() {
  std::shared_ptr<const Mesh> result;
  std::string name;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!HasResult())
      return Refusal(404, "there is no result to edit further yet");
    result = std::make_shared<const Mesh>(solve_->result);
    name = solve_->name + "_" + std::to_string(solve_->id);
  }
  return ReplaceInput(result, name);
}

// The input's remeshed copy becomes the input (docs/solver.md, "Poor
// meshes"): what a page offers where the input's slivers stall or fray
// its solves.
StudioResponse Studio::RemeshInput() {
  std::shared_ptr<const Mesh> input;
  std::string name;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (Running()) return Busy();
    input = input_;
    name = name_;
  }
  return ReplaceInput(std::make_shared<const Mesh>(RemeshIsotropic(*input)),
                      name + "_remeshed");
}

// `mesh` becomes the input: every tab reloads it, and the last result goes
// (it belongs to the old input).
StudioResponse Studio::ReplaceInput(std::shared_ptr<const Mesh> mesh,
                                    const std::string& name) {
  nlohmann::ordered_json data =
      ViewerData(InputViewerPage(name, *mesh, options_));
  std::lock_guard<std::mutex> lock(mutex_);
  if (Running()) return Busy();
  input_ = mesh;
  name_ = name;
  data["generation"] = ++generation_;
  input_json_ = data.dump();
  solve_.reset();
  Changed();
  return {200, "application/json",
          nlohmann::json({{"name", name_},
                          {"vertices", mesh->num_vertices()},
                          {"faces", mesh->num_faces()},
                          {"generation", generation_}})
              .dump(),
          ""};
}

StudioResponse Studio::StartSolve(const StudioRequest& r) {
  const nlohmann::json request = nlohmann::json::parse(r.body);
  auto solve = std::make_shared<Solve>();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (Running()) return Busy();
    solve->mesh = input_;
    solve->name = name_;
  }
  const Mesh& mesh = *solve->mesh;
  const MeshTopology topology = BuildTopology(mesh);
  const EditContext context{mesh, topology,
                            AverageOneRingRadius(mesh, topology),
                            options_.principal_rule, options_.region_reach};
  solve->targets =
      TargetsFromSpec(SpecOfRequest(request).dump(), context, "the request");
  solve->fixed = VertexFlags(request.value("fixed", nlohmann::json()),
                             mesh.num_vertices(), "fixed");
  solve->region = VertexFlags(request.value("region", nlohmann::json()),
                              mesh.num_vertices(), "region");
  solve->request = request;
  std::lock_guard<std::mutex> lock(mutex_);
  if (Running()) return Busy();
  if (solve->mesh != input_)
    return Refusal(409,
                   "the mesh changed while the request was read; send "
                   "it again");
  if (worker_.joinable()) worker_.join();  // the last solve, ended
  solve->id = ++solves_;
  solve_ = solve;
  stop_ = false;
  Changed();
  worker_ = std::thread([this, solve] { Run(solve); });
  return {202, "application/json",
          nlohmann::json({{"solve", solve->id}}).dump(), ""};
}

void Studio::Run(std::shared_ptr<Solve> solve) {
  ReconstructionOptions options = options_;
  options.progress = [this, solve](const ProgressEvent& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    solve->seconds = e.seconds;
    if (e.outer) {
      solve->seconds_left = e.seconds_left;
      solve->events.push_back({{"outer", e.outer_iteration + 1},
                               {"sigma", e.sigma},
                               {"seconds", e.seconds},
                               {"level", e.level},
                               {"levels", e.levels}});
    } else {
      ++solve->lm_iterations;
    }
    Changed();
  };
  options.interrupted = [this] { return stop_.load(); };
  try {
    const ReconstructionResult result =
        Reconstruct(*solve->mesh, solve->targets, solve->fixed, options);
    nlohmann::ordered_json report = ReportToJson(result.report);
    report["input"] = solve->name;
    report["vertices"] = solve->mesh->num_vertices();
    report["faces"] = solve->mesh->num_faces();
    report["request"] = solve->request;
    report["options"] = OptionsToJson(options_);
    const ViewerPage page = EditViewerPage(
        EditTitle(solve->name, solve->request.value("op", std::string()),
                  result.report.sigma),
        *solve->mesh, result.mesh, &result.targets[0], solve->fixed,
        solve->region, result.report.flagged_vertices, options_, report);
    const nlohmann::ordered_json data = ViewerData(page);
    std::string viewer_json = data.dump();
    std::string page_html = ViewerHtml(page.title, data);
    std::lock_guard<std::mutex> lock(mutex_);
    solve->result = result.mesh;
    solve->report_json = report.dump() + "\n";
    solve->viewer_json = std::move(viewer_json);
    solve->page_html = std::move(page_html);
    solve->state = result.report.interrupted ? "stopped" : "done";
    Changed();
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    solve->state = "failed";
    solve->message = e.what();
    Changed();
  }
}

nlohmann::ordered_json Studio::StatusJson() const {
  nlohmann::ordered_json j = {{"version", version_},
                              {"input", name_},
                              {"generation", generation_},
                              {"vertices", input_->num_vertices()}};
  if (!solve_) {
    j["solve"] = nullptr;
    return j;
  }
  const Solve& s = *solve_;
  double progress = s.state == "running" ? 0 : 1;
  if (s.state == "running" && s.seconds_left >= 0)
    progress = s.seconds / (s.seconds + s.seconds_left + 1e-9);
  else if (s.state == "running")
    progress = std::min(0.9, static_cast<double>(s.events.size()) /
                                 std::max(1, options_.max_outer_iterations));
  j["solve"] = {{"id", s.id},
                {"state", s.state},
                {"request", s.request},
                {"events", s.events},
                {"lm_iterations", s.lm_iterations},
                {"seconds", s.seconds},
                {"seconds_left", s.seconds_left},
                {"progress", progress},
                {"message", s.message}};
  return j;
}

bool Studio::Running() const { return solve_ && solve_->state == "running"; }

bool Studio::HasResult() const {
  return solve_ && (solve_->state == "done" || solve_->state == "stopped");
}

StudioResponse Studio::Busy() const {
  return Refusal(409, "solve " + std::to_string(solve_->id) +
                          " is running; wait for it to end or stop it");
}

void Studio::Changed() {
  ++version_;
  changed_.notify_all();
}

// The status now, or once it changes from the version the client has
// ("?after=VERSION", as the last status said): a long poll, so that every
// outer iteration reaches every client as it comes.
StudioResponse Studio::Status(const StudioRequest& r) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto after = r.query.find("after");
  if (after != r.query.end()) {
    const long seen = std::strtol(after->second.c_str(), nullptr, 10);
    changed_.wait_for(
        lock, std::chrono::duration<double>(limits_.status_wait_seconds),
        [&] { return version_ != seen || closing_; });
  }
  return {200, "application/json", StatusJson().dump(), ""};
}

StudioResponse Studio::Stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!Running()) return Refusal(409, "no solve is running");
  stop_ = true;
  return {200, "application/json",
          nlohmann::json({{"stopping", solve_->id}}).dump(), ""};
}

StudioResponse Studio::ResultData() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!HasResult()) return Refusal(404, "there is no result yet");
  return {200, "application/json", solve_->viewer_json, ""};
}

StudioResponse Studio::Download(const std::string& file) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!HasResult()) return Refusal(404, "there is no result to download yet");
  const std::shared_ptr<Solve> solve = solve_;
  const std::string stem = solve->name + "_" + std::to_string(solve->id) + "_";
  for (const char* mesh_file : kResultFiles)
    if (file == mesh_file) {
      WriteOptions binary;
      binary.binary = file != "result.obj" && file != "result.off";
      return {200, "application/octet-stream",
              MeshFileContent(file, solve->result, binary), stem + file};
    }
  if (file == "report.json")
    return {200, "application/json", solve->report_json, stem + file};
  if (file == "page.html")
    return {200, "text/html; charset=utf-8", solve->page_html, stem + file};
  if (file == "region.txt" || file == "fixed.txt") {
    std::string ids;
    for (int v :
         SelectedVertices(file == "fixed.txt" ? solve->fixed : solve->region))
      ids += std::to_string(v) + "\n";
    return {200, "text/plain", ids, stem + file};
  }
  return Refusal(404, "no such download: '" + file +
                          "' (result.ply, result.obj, result.off, "
                          "result.stl, report.json, page.html, region.txt, "
                          "fixed.txt)");
}

}  // namespace cdsp
