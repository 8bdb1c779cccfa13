#include "cdsp/io/mesh_validation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "cdsp/core/disjoint_sets.h"
#include "cdsp/core/edge_incidence.h"
#include "cdsp/core/mesh_geometry.h"

namespace cdsp {
namespace {

const char* Describe(MeshProblemKind kind, bool plural) {
  switch (kind) {
    case MeshProblemKind::kNoFaces:
      return "the mesh has no faces";
    case MeshProblemKind::kNotATriangle:
      return plural ? "faces are not triangles" : "face is not a triangle";
    case MeshProblemKind::kTooFewVertices:
      return plural ? "faces have fewer than 3 vertices"
                    : "face has fewer than 3 vertices";
    case MeshProblemKind::kIndexOutOfRange:
      return plural ? "faces refer to vertices that do not exist"
                    : "face refers to a vertex that does not exist";
    case MeshProblemKind::kNonFiniteCoordinate:
      return plural ? "vertices have NaN or infinite coordinates"
                    : "vertex has a NaN or infinite coordinate";
    case MeshProblemKind::kRepeatedIndex:
      return plural ? "degenerate faces use a vertex twice"
                    : "degenerate face uses a vertex twice";
    case MeshProblemKind::kZeroArea:
      return plural ? "degenerate faces have zero area"
                    : "degenerate face has zero area";
    case MeshProblemKind::kNonManifoldEdge:
      return plural ? "non-manifold edges" : "non-manifold edge";
    case MeshProblemKind::kNonManifoldVertex:
      return plural ? "non-manifold vertices" : "non-manifold vertex";
    case MeshProblemKind::kInconsistentOrientation:
      return plural ? "edges with inconsistent orientation"
                    : "edge with inconsistent orientation";
    case MeshProblemKind::kUnreferencedVertex:
      return plural ? "unreferenced vertices (kept in place)"
                    : "unreferenced vertex (kept in place)";
  }
  return "unknown problem";
}

// Records occurrences of one kind, keeping the description of the first.
class ProblemCounter {
 public:
  explicit ProblemCounter(MeshProblemKind kind) : kind_(kind) {}
  template <typename DescribeFirst>
  void Add(DescribeFirst&& describe_first) {
    if (count_++ == 0) first_ = describe_first();
  }
  void AppendTo(MeshValidation& validation) const {
    if (count_ > 0)
      validation.problems.push_back(MakeMeshProblem(kind_, count_, first_));
  }
  int count() const { return count_; }

 private:
  MeshProblemKind kind_;
  int count_ = 0;
  std::string first_;
};

std::string FaceText(const Mesh& mesh, int f) {
  const auto& t = mesh.faces[f];
  return "face " + std::to_string(f) + " (" + std::to_string(t[0]) + ", " +
         std::to_string(t[1]) + ", " + std::to_string(t[2]) + ")";
}

}  // namespace

bool MeshValidation::ok() const {
  return std::none_of(problems.begin(), problems.end(),
                      [](const MeshProblem& p) { return p.is_error(); });
}

std::vector<MeshProblem> MeshValidation::errors() const {
  std::vector<MeshProblem> result;
  for (const auto& p : problems)
    if (p.is_error()) result.push_back(p);
  return result;
}

MeshProblem MakeMeshProblem(MeshProblemKind kind, int count,
                            std::string first) {
  MeshProblem problem;
  problem.kind = kind;
  problem.count = count;
  problem.first = std::move(first);
  if (kind == MeshProblemKind::kNoFaces) {
    problem.message = Describe(kind, false);
  } else {
    problem.message = std::to_string(count) + " " + Describe(kind, count > 1) +
                      " (first: " + problem.first + ")";
  }
  return problem;
}

namespace {

ProblemCounter NonFiniteVertices(const Mesh& mesh) {
  ProblemCounter non_finite(MeshProblemKind::kNonFiniteCoordinate);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.vertex(v).allFinite()) continue;
    non_finite.Add([&] {
      std::ostringstream s;
      s << "vertex " << v << " at (" << mesh.vertex(v).x() << ", "
        << mesh.vertex(v).y() << ", " << mesh.vertex(v).z() << ")";
      return s.str();
    });
  }
  return non_finite;
}

ProblemCounter OutOfRangeIndices(const Mesh& mesh) {
  const int n = mesh.num_vertices();
  ProblemCounter out_of_range(MeshProblemKind::kIndexOutOfRange);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int index : mesh.faces[f]) {
      if (index >= 0 && index < n) continue;
      out_of_range.Add([&] {
        return FaceText(mesh, f) + " refers to vertex " +
               std::to_string(index) + " of " + std::to_string(n);
      });
      break;
    }
  }
  return out_of_range;
}

bool RepeatsAnIndex(const std::array<int, 3>& t) {
  return t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
}

// Faces with a repeated index, and faces of zero area (NaN coordinates are
// reported for their vertices instead).
void CheckFaces(const Mesh& mesh, MeshValidation& validation) {
  ProblemCounter repeated(MeshProblemKind::kRepeatedIndex);
  ProblemCounter zero_area(MeshProblemKind::kZeroArea);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.faces[f];
    if (RepeatsAnIndex(t)) {
      repeated.Add([&] { return FaceText(mesh, f); });
      continue;
    }
    if (!mesh.vertex(t[0]).allFinite() || !mesh.vertex(t[1]).allFinite() ||
        !mesh.vertex(t[2]).allFinite())
      continue;
    if (IsZeroAreaFace(mesh, f))
      zero_area.Add([&] { return FaceText(mesh, f); });
  }
  repeated.AppendTo(validation);
  zero_area.AppendTo(validation);
}

// Edges in more than two faces, or whose two faces run the same way; and
// the fans: corners (face, vertex) that share an edge around a vertex
// belong to one fan, and a manifold vertex has exactly one.
struct EdgeChecks {
  ProblemCounter non_manifold;
  ProblemCounter orientation;
  internal::DisjointSets fans;
};

EdgeChecks CheckEdges(const Mesh& mesh) {
  const EdgeIncidence incidence = BuildEdgeIncidence(mesh);
  EdgeChecks checks{ProblemCounter(MeshProblemKind::kNonManifoldEdge),
                    ProblemCounter(MeshProblemKind::kInconsistentOrientation),
                    internal::DisjointSets(3 * mesh.num_faces())};
  auto corner_of = [&](int face, int vertex) {
    const auto& t = mesh.faces[face];
    return 3 * face + (t[0] == vertex ? 0 : t[1] == vertex ? 1 : 2);
  };
  for (int e = 0; e < incidence.num_edges(); ++e) {
    const int uses = incidence.num_uses(e);
    const auto [a, b] = incidence.edges[e];
    auto edge_text = [&, a = a, b = b] {
      std::string text =
          "edge " + std::to_string(a) + "-" + std::to_string(b) + " in faces";
      for (int k = 0; k < uses; ++k)
        text += " " + std::to_string(incidence.use(e, k).face);
      return text;
    };
    if (uses > 2) checks.non_manifold.Add(edge_text);
    if (uses == 2 && incidence.use(e, 0).forward == incidence.use(e, 1).forward)
      checks.orientation.Add(edge_text);
    const EdgeUse& first = incidence.use(e, 0);
    for (int k = 1; k < uses; ++k) {
      const EdgeUse& other = incidence.use(e, k);
      checks.fans.Union(corner_of(first.face, a), corner_of(other.face, a));
      checks.fans.Union(corner_of(first.face, b), corner_of(other.face, b));
    }
  }
  return checks;
}

// Vertices with more than one fan of faces, and vertices no face uses.
void CheckVertices(const Mesh& mesh, internal::DisjointSets& fans,
                   ProblemCounter& non_manifold_vertex,
                   ProblemCounter& unreferenced) {
  const int n = mesh.num_vertices();
  std::vector<int> fan_of(n, -1);
  std::vector<int> extra_fans(n, 0);
  std::vector<bool> referenced(n, false);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.faces[f];
    for (int v : t) referenced[v] = true;
    if (RepeatsAnIndex(t)) continue;
    for (int c = 0; c < 3; ++c) {
      const int root = fans.Find(3 * f + c);
      int& known = fan_of[t[c]];
      if (known < 0) {
        known = root;
      } else if (known != root && fans.Find(known) != root) {
        // A second fan: merge so that a third is counted once more, not twice.
        fans.Union(known, root);
        ++extra_fans[t[c]];
      }
    }
  }
  for (int v = 0; v < n; ++v) {
    if (extra_fans[v] > 0) {
      non_manifold_vertex.Add([&] {
        return "vertex " + std::to_string(v) + " has " +
               std::to_string(extra_fans[v] + 1) + " separate fans of faces";
      });
    }
    if (!referenced[v])
      unreferenced.Add([&] { return "vertex " + std::to_string(v); });
  }
}

}  // namespace

MeshValidation ValidateMesh(const Mesh& mesh) {
  MeshValidation validation;
  const ProblemCounter non_finite = NonFiniteVertices(mesh);
  if (mesh.faces.empty()) {
    validation.problems.push_back(
        MakeMeshProblem(MeshProblemKind::kNoFaces, 1, ""));
    non_finite.AppendTo(validation);
    return validation;
  }
  const ProblemCounter out_of_range = OutOfRangeIndices(mesh);
  non_finite.AppendTo(validation);
  out_of_range.AppendTo(validation);
  // Without valid indices there is no topology to inspect.
  if (out_of_range.count() > 0) return validation;
  CheckFaces(mesh, validation);
  EdgeChecks edges = CheckEdges(mesh);
  edges.non_manifold.AppendTo(validation);
  ProblemCounter non_manifold_vertex(MeshProblemKind::kNonManifoldVertex);
  ProblemCounter unreferenced(MeshProblemKind::kUnreferencedVertex);
  CheckVertices(mesh, edges.fans, non_manifold_vertex, unreferenced);
  non_manifold_vertex.AppendTo(validation);
  edges.orientation.AppendTo(validation);
  unreferenced.AppendTo(validation);
  return validation;
}

}  // namespace cdsp
