"""The README's demo from Python: bunny00's curvatures clamped to [-54, 88]
with its base fixed, rebuilt, and a before/after picture.

    PYTHONPATH=build/python python3 python/examples/readme_demo.py \
        build/data/cgal/meshes/bunny00.off out
"""
import os
import sys

import numpy as np

import cdsp


def main(mesh_path, out):
    V, F = cdsp.read_mesh(mesh_path)
    c = cdsp.principal_curvatures(V, F)
    # Any array expression is an edit; this one is cdsp_edit --op=clamp.
    k1, k2 = np.clip(c.k1, -54, 88), np.clip(c.k2, -54, 88)
    V2, report = cdsp.reconstruct(
        V, F, k1, k2, fixed=V[:, 1] < -0.48,
        progress=lambda e: e["outer"] and print(
            f"outer {e['outer_iteration'] + 1}: sigma {e['sigma']:.4f}"))
    os.makedirs(out, exist_ok=True)
    cdsp.write_mesh(os.path.join(out, "bunny00_clamped.ply"), V2, F, binary=True)
    # Mean curvature before and after on one color range.
    after = cdsp.principal_curvatures(V2, F)
    h_before, h_after = 0.5 * (c.k1 + c.k2), 0.5 * (after.k1 + after.k2)
    half_range = np.percentile(np.abs(h_before), 95)
    pictures = [cdsp.render(V, F, field=h, half_range=half_range) for h in
                (h_before, 0.5 * (k1 + k2))] + [
                    cdsp.render(V2, F, field=h_after, half_range=half_range)]
    cdsp.write_png(os.path.join(out, "bunny00_before_target_after.png"),
                   np.concatenate(pictures, axis=1))
    print(f"sigma {report['sigma']:.4f}, {report['lm_iterations']} LM "
          f"iterations, smallest angle {report['smallest_angle_degrees']:.1f}°")


if __name__ == "__main__":
    main(*(sys.argv[1:3] if len(sys.argv) == 3 else
           ("build/data/cgal/meshes/bunny00.off", "out")))
