"""Blender's view of an avatar GLB: runs inside Blender's own Python (bpy), never imported by the project.

    blender -b --factory-startup --python-exit-code 1 --python blender_check.py -- --glb avatar.glb \
        --out report.json [--bone lowerarm01.L] [--angle-deg 90] [--axis X] [--frames 0 24 48]

Imports the GLB with Blender's glTF importer, then writes report.json:
    armatures    per armature object: name, bone names (in Blender's order), per bone its parent, head and tail
                 (rest, glTF frame) and its local axes X, Y (along the bone) and Z in the glTF frame
    actions      per action the importer made from the glTF animations: name, frame range, animated bones
    meshes       per mesh object: name, parent and parent type, armature modifier's object, vertex and
                 triangle count, material names, vertex group names, min/max over vertices of the sum of
                 group weights, how many vertices have no group; and, when a bone was posed, the displacement
                 of its evaluated vertices: how many moved more than 1 cm, their mean x, the largest move,
                 how many moved with no weight on the bone or its descendants (should be 0)
    frame_opened, fps   the scene frame Blender opens the file on, and its frames per second (glTF time t
                 is frame t * fps)
    positions    the .npz beside the report: per mesh (V, 3) evaluated world positions `<name>/imported`,
                 `<name>/frame_<f>` (each of --frames), `<name>/rest`, `<name>/posed`; `<name>/triangles` (T, 3)
                 vertex indices and `<name>/moving_weight` (V,): each vertex's weight on the posed bone and its
                 descendants
Positions are in the glTF frame (metres, +Y up), undoing the importer's Y-up to Z-up turn, so they compare with
the GLB's own data. "imported" is what Blender shows on opening the file: the importer makes the first glTF clip
the armature's action, on the scene's frame 1; "frame_<f>" the same clip on frame f. Then, with the animation
detached: "rest" is the bind pose (every pose bone reset), "posed" the bind pose plus the rotation of --bone by
--angle-deg about its own local --axis, set in pose mode.
"""
import argparse
import json
import math
import sys

import bpy
import numpy as np

# Debian's numpy 1.24 dropped np.bool, which Blender 3.4's glTF importer still calls for NORMAL data.
if "bool" not in vars(np):  # (hasattr would warn)
    np.bool = bool

MOVED_M = 0.01  # a vertex "moved" when it went further than 1 cm

# Blender world (Z up) -> glTF (Y up): the inverse of the importer's (x, y, z) -> (x, -z, y).
TO_GLTF = np.array(((1, 0, 0, 0), (0, 0, 1, 0), (0, -1, 0, 0), (0, 0, 0, 1)), dtype=float)


def _arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="blender_check.py")
    parser.add_argument("--glb", required=True)
    parser.add_argument("--out", required=True, help="report .json; the positions go to the same name .npz")
    parser.add_argument("--bone", default=None, help="the bone to rotate (none: only the rest pose)")
    parser.add_argument("--angle-deg", type=float, default=90.0)
    parser.add_argument("--axis", choices=("X", "Y", "Z"), default="X", help="the bone's own local axis")
    parser.add_argument("--frames", type=int, nargs="*", default=[], help="frames of the clip to evaluate")
    return parser.parse_args(argv)


def _gltf_points(matrix_world, points):
    """(N, 3) Blender local points -> (N, 3) glTF-frame world points."""
    m = TO_GLTF @ np.array(matrix_world)
    return points @ m[:3, :3].T + m[:3, 3]


def _gltf_vector(vector):
    return [float(vector.x), float(vector.z), float(-vector.y)]


def _armature_report(armature):
    to_world = armature.matrix_world
    bones = []
    for bone in armature.data.bones:
        axes = (to_world.to_3x3() @ bone.matrix_local.to_3x3()).transposed()  # rows: the bone's X, Y, Z
        bones.append({
            "name": bone.name,
            "parent": bone.parent.name if bone.parent else None,
            "head": _gltf_vector(to_world @ bone.head_local),
            "tail": _gltf_vector(to_world @ bone.tail_local),
            "axes": {name: _gltf_vector(axis) for name, axis in zip("XYZ", axes)},
        })
    return {"name": armature.name, "bone_names": [b["name"] for b in bones], "bones": bones}


def _action_report(action):
    bones = sorted({c.data_path.split('"')[1] for c in action.fcurves if c.data_path.startswith("pose.bones[")})
    return {"name": action.name, "frame_range": [float(f) for f in action.frame_range],
            "fcurves": len(action.fcurves), "bones": bones}


def _detach_animation():
    """Unhook every action and NLA track so that nothing overrides the pose set below."""
    for obj in bpy.data.objects:
        if obj.animation_data is not None:
            obj.animation_data.action = None
            for track in list(obj.animation_data.nla_tracks):
                obj.animation_data.nla_tracks.remove(track)


def _weights(obj):
    """Per vertex: the sum of its group weights, and the groups it is in (index -> weight)."""
    sums = np.zeros(len(obj.data.vertices))
    members = []
    for vertex in obj.data.vertices:
        groups = {g.group: g.weight for g in vertex.groups}
        sums[vertex.index] = sum(groups.values())
        members.append(groups)
    return sums, members


def _evaluated(obj):
    """(V, 3) world positions of the evaluated (deformed) mesh, glTF frame, and its (T, 3) triangles."""
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    points = np.empty(len(mesh.vertices) * 3)
    mesh.vertices.foreach_get("co", points)
    mesh.calc_loop_triangles()
    triangles = np.empty(len(mesh.loop_triangles) * 3, dtype=np.int64)
    mesh.loop_triangles.foreach_get("vertices", triangles)
    world = _gltf_points(evaluated.matrix_world, points.reshape(-1, 3))
    evaluated.to_mesh_clear()
    return world, triangles.reshape(-1, 3)


def _set_pose(armature, bone_name, angle, axis):
    """Reset every pose bone of the armature, then rotate one about its own local axis (pose mode)."""
    bpy.context.view_layer.objects.active = armature
    bpy.ops.object.mode_set(mode="POSE")
    for pose_bone in armature.pose.bones:
        pose_bone.rotation_mode = "QUATERNION"
        pose_bone.location = (0.0, 0.0, 0.0)
        pose_bone.rotation_quaternion = (1.0, 0.0, 0.0, 0.0)
        pose_bone.scale = (1.0, 1.0, 1.0)
    if bone_name is not None:
        unit = np.array({"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}[axis])
        armature.pose.bones[bone_name].rotation_quaternion = (np.cos(angle / 2), *(np.sin(angle / 2) * unit))
    bpy.ops.object.mode_set(mode="OBJECT")
    bpy.context.view_layer.update()


def _mesh_report(obj, rest, triangles, posed, moving, arrays):
    """A mesh object's entry in the report; its arrays (rest, triangles, and when posed: posed, moving_weight)
    go into `arrays` under `<name>/`."""
    sums, members = _weights(obj)
    modifiers = [m for m in obj.modifiers if m.type == "ARMATURE"]
    entry = {
        "name": obj.name,
        "parent": obj.parent.name if obj.parent else None,
        "parent_type": obj.parent_type if obj.parent else None,
        "armature_modifier": modifiers[0].object.name if modifiers and modifiers[0].object else None,
        "vertex_count": len(obj.data.vertices),
        "triangle_count": int(len(triangles)),
        "materials": [m.name for m in obj.data.materials if m is not None],
        "vertex_groups": [g.name for g in obj.vertex_groups],
        "weight_sum_min": float(sums.min()) if len(sums) else None,
        "weight_sum_max": float(sums.max()) if len(sums) else None,
        "vertices_without_group": int(sum(1 for m in members if not m)),
    }
    arrays[f"{obj.name}/rest"] = rest
    arrays[f"{obj.name}/triangles"] = triangles
    if posed is None:
        return entry
    arrays[f"{obj.name}/posed"] = posed
    distance = np.linalg.norm(posed - rest, axis=1)
    moved = distance > MOVED_M
    group_names = {g.index: g.name for g in obj.vertex_groups}
    moving_weight = np.array([sum(w for i, w in m.items() if group_names[i] in moving) for m in members],
                             dtype=float).reshape(-1)
    arrays[f"{obj.name}/moving_weight"] = moving_weight
    bound = moving_weight > 0
    entry["displacement"] = {
        "moved": int(moved.sum()),
        "moved_mean_x": float(posed[moved, 0].mean()) if moved.any() else None,
        "rest_mean_x_of_moved": float(rest[moved, 0].mean()) if moved.any() else None,
        "max_displacement": float(distance.max(initial=0.0)),
        "bound": int(bound.sum()),
        "moved_unbound": int((moved & ~bound).sum()),
    }
    return entry


def main():
    args = _arguments()
    bpy.ops.wm.read_factory_settings(use_empty=True)
    result = bpy.ops.import_scene.gltf(filepath=args.glb)
    if "FINISHED" not in result:
        raise SystemExit(f"the glTF importer returned {result}")
    armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
    meshes = [o for o in bpy.data.objects if o.type == "MESH"]
    report = {
        "blender": bpy.app.version_string,
        "objects": sorted(o.name for o in bpy.data.objects),
        "armatures": [_armature_report(a) for a in armatures],
        "actions": [_action_report(a) for a in bpy.data.actions],
        "meshes": {},
    }
    posed_armature, moving = None, set()
    if args.bone is not None:
        owners = [a for a in armatures if args.bone in a.data.bones]
        if not owners:
            bones = sorted({b.name for a in armatures for b in a.data.bones})
            raise SystemExit(f"no armature has a bone {args.bone!r}; bones: {bones}")
        posed_armature = owners[0]
        moving = {args.bone} | {b.name for b in posed_armature.data.bones[args.bone].children_recursive}
    # As Blender opens the file: its importer makes the first glTF clip the armature's action and the scene
    # stays on frame 1, so what shows is the clip 1/24 s in, not the nodes' own pose.
    scene = bpy.context.scene
    report["frame_opened"] = scene.frame_current
    as_imported = {obj.name: _evaluated(obj)[0] for obj in meshes}
    report["fps"] = scene.render.fps / scene.render.fps_base
    at_frames = {}
    for frame in args.frames:
        scene.frame_set(frame)
        at_frames[frame] = {obj.name: _evaluated(obj)[0] for obj in meshes}
    _detach_animation()
    for armature in armatures:
        _set_pose(armature, None, 0.0, args.axis)
    rest = {obj.name: _evaluated(obj) for obj in meshes}
    if posed_armature is not None:
        _set_pose(posed_armature, args.bone, math.radians(args.angle_deg), args.axis)
    arrays = {}
    for obj in meshes:
        arrays[f"{obj.name}/imported"] = as_imported[obj.name]
        for frame, positions in at_frames.items():
            arrays[f"{obj.name}/frame_{frame}"] = positions[obj.name]
        posed = _evaluated(obj)[0] if posed_armature is not None else None
        report["meshes"][obj.name] = _mesh_report(obj, *rest[obj.name], posed, moving, arrays)
    report["posed_bone"] = None if posed_armature is None else {
        "armature": posed_armature.name, "bone": args.bone, "angle_deg": args.angle_deg, "axis": args.axis,
        "moving_bones": sorted(moving)}
    positions_path = args.out[:-5] + ".npz" if args.out.endswith(".json") else args.out + ".npz"
    np.savez(positions_path, **arrays)
    report["positions"] = positions_path
    with open(args.out, "w") as handle:
        json.dump(report, handle, indent=1)


if __name__ == "__main__":  # run with --python-exit-code so that an exception is a non-zero exit
    main()
