#include "cdsp/openmesh/openmesh_smoothing.h"

#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>

#include "cdsp/openmesh/openmesh_conversion.h"

namespace cdsp {

Mesh OpenMeshLaplaceSmoothing(const Mesh& mesh, int steps) {
  OpenMeshTriangleMesh openmesh = ToOpenMesh(mesh);
  using Smoother =
      OpenMesh::Smoother::JacobiLaplaceSmootherT<OpenMeshTriangleMesh>;
  Smoother smoother(openmesh);
  smoother.initialize(Smoother::Tangential_and_Normal, Smoother::C0);
  smoother.smooth(steps);
  return FromOpenMesh(openmesh);
}

}  // namespace cdsp
