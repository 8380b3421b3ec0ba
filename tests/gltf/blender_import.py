# Run by Blender: blender -b --factory-startup --python blender_import.py -- FILE.glb JOINTS.tsv DURATION
# Imports FILE.glb with Blender's own glTF importer and checks what a Blender user gets: the
# import finishes, one armature whose bones are the joints of JOINTS.tsv with their heads at the
# joint centres within 1 mm (Blender is +Z up: (x, y, z) in glTF is (x, -z, y)), one mesh bound
# to it with a vertex group per joint, and with DURATION > 0 an action of that length.
# Prints "BLENDER OK ..." or "BLENDER FAIL ..." and exits 0 or 1.
import sys

import bpy

# Debian's Blender 3.4 importer uses numpy.bool, which numpy 1.24 removed (Debian bookworm
# ships both); the alias is the builtin bool.
try:
    import numpy
    if not hasattr(numpy, "bool"):
        numpy.bool = bool
except ImportError:
    pass


def fail(msg):
    print(f"BLENDER FAIL {msg}")
    sys.stdout.flush()
    sys.exit(1)


argv = sys.argv[sys.argv.index("--") + 1:]
glb, joints_tsv, duration = argv[0], argv[1], float(argv[2])
bpy.ops.wm.read_factory_settings(use_empty=True)
try:
    r = bpy.ops.import_scene.gltf(filepath=glb)
except Exception as e:  # the operator raises on importer errors
    fail(f"import raised: {e}")
if r != {"FINISHED"}:
    fail(f"import returned {r}")
joints = []
with open(joints_tsv) as f:
    for line in f:
        if line.strip() and not line.startswith("#"):
            n, x, y, z = line.split("\t")[:4]
            joints.append((n, (float(x), -float(z), float(y))))
arms = [o for o in bpy.data.objects if o.type == "ARMATURE"]
meshes = [o for o in bpy.data.objects if o.type == "MESH"]
if len(arms) != 1 or len(meshes) != 1:
    fail(f"{len(arms)} armatures and {len(meshes)} meshes, expected 1 and 1")
arm, mesh = arms[0], meshes[0]
bones = {b.name: b for b in arm.data.bones}
missing = [n for n, _ in joints if n not in bones]
if missing or len(bones) != len(joints):
    fail(f"bones {sorted(bones)} are not the joints {[n for n, _ in joints]}")
worst = 0.0
for n, p in joints:
    h = arm.matrix_world @ bones[n].head_local
    worst = max(worst, max(abs(h[k] - p[k]) for k in range(3)))
if worst > 1e-3:
    fail(f"bone heads are up to {worst * 1e3:.3f} mm from joints.tsv")
mods = [m for m in mesh.modifiers if m.type == "ARMATURE" and m.object == arm]
groups = {g.name for g in mesh.vertex_groups}
if not mods or not all(n in groups for n, _ in joints):
    fail(f"the mesh is not bound to the armature with a group per joint (groups {sorted(groups)})")
msg = f"{len(bones)} bones within {worst * 1e3:.4f} mm, mesh of {len(mesh.data.vertices)} vertices bound"
if duration > 0:
    fps = bpy.context.scene.render.fps / bpy.context.scene.render.fps_base
    if not bpy.data.actions:
        fail("no action imported")
    lengths = [(a.frame_range[1] - a.frame_range[0]) / fps for a in bpy.data.actions]
    if not any(abs(L - duration) < 2.0 / fps for L in lengths):
        fail(f"actions last {lengths} s, the motion {duration} s")
    msg += f", action of {max(lengths):.3f} s"
print(f"BLENDER OK {msg}")
sys.stdout.flush()
sys.exit(0)
