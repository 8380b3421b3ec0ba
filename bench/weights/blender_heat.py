# Blender's bone heat ("Automatic Weights") on a mesh and the joints hanimkit found, headless:
#   blender -b --factory-startup --python blender_heat.py -- MESH.ply JOINTS.tsv OUT.tsv
# The armature has a bone from every H-Anim LOA-1 joint to each of its children, named after the
# joint ("sacroiliac", "sacroiliac#1", ... when it has several: its weight is their sum), and
# one from each leaf joint towards the end of its body part (the top of the head, 0.7 x forearm
# past the wrist, 0.6 x foot past the ball of the foot). Mesh and bones are scaled x10 first: at 1.8 units tall Blender's bone heat
# weights nothing (its heat and visibility thresholds are absolute). OUT.tsv: one line per
# vertex-group entry, "vertex<TAB>joint<TAB>weight", then "# time_s<TAB>..." and
# "# cpu_s<TAB>..." with the wall and CPU time (all of Blender's threads) of the parenting
# operator alone.
import sys
import time

import bpy
from mathutils import Matrix, Vector

argv = sys.argv[sys.argv.index("--") + 1:]
mesh_path, joints_path, out_path = argv[0], argv[1], argv[2]
SCALE = 10.0

# H-Anim 2.0 LOA 1: the parent of every joint
PARENT = {
    "humanoid_root": None, "sacroiliac": "humanoid_root",
    "l_hip": "sacroiliac", "l_knee": "l_hip", "l_talocrural": "l_knee",
    "l_metatarsophalangeal_2": "l_talocrural",
    "r_hip": "sacroiliac", "r_knee": "r_hip", "r_talocrural": "r_knee",
    "r_metatarsophalangeal_2": "r_talocrural",
    "vl5": "sacroiliac", "skullbase": "vl5",
    "l_shoulder": "vl5", "l_elbow": "l_shoulder", "l_radiocarpal": "l_elbow",
    "r_shoulder": "vl5", "r_elbow": "r_shoulder", "r_radiocarpal": "r_elbow",
}
CHILDREN = {j: [c for c, p in PARENT.items() if p == j] for j in PARENT}

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_mesh.ply(filepath=mesh_path)
obj = bpy.context.selected_objects[0]
obj.data.transform(Matrix.Scale(SCALE, 4))

J = {}
for line in open(joints_path):
    if line.startswith("#") or not line.strip():
        continue
    f = line.rstrip("\n").split("\t")
    J[f[0]] = Vector((float(f[1]), float(f[2]), float(f[3]))) * SCALE
missing = [j for j in PARENT if j not in J]
if missing:
    sys.exit("joints missing from %s: %s" % (joints_path, ", ".join(missing)))

ymax = max(v.co.y for v in obj.data.vertices)  # hanimkit's frame: +Y up


def leaf_tail(j):
    if j == "skullbase":
        return Vector((J[j].x, ymax, J[j].z))
    p = J[PARENT[j]]
    if j.endswith("radiocarpal"):
        return J[j] + 0.7 * (J[j] - p)
    d = J[j] - p  # toes: forwards, level with the ball of the foot
    d.y = 0
    return J[j] + 0.6 * d


arm = bpy.data.armatures.new("hanim")
aobj = bpy.data.objects.new("hanim", arm)
bpy.context.scene.collection.objects.link(aobj)
bpy.context.view_layer.objects.active = aobj
bpy.ops.object.mode_set(mode="EDIT")
first = {}
for j in PARENT:
    tails = [J[c] for c in CHILDREN[j]] or [leaf_tail(j)]
    for k, t in enumerate(tails):
        b = arm.edit_bones.new(j if k == 0 else "%s#%d" % (j, k))
        b.head = J[j]
        b.tail = t
        if PARENT[j]:
            b.parent = first[PARENT[j]]
            b.use_connect = False
        first.setdefault(j, b)
bpy.ops.object.mode_set(mode="OBJECT")

bpy.ops.object.select_all(action="DESELECT")
obj.select_set(True)
aobj.select_set(True)
bpy.context.view_layer.objects.active = aobj
t0, c0 = time.perf_counter(), time.process_time()
bpy.ops.object.parent_set(type="ARMATURE_AUTO")
t, cpu = time.perf_counter() - t0, time.process_time() - c0

names = {g.index: g.name for g in obj.vertex_groups}
with open(out_path, "w") as out:
    out.write("# vertices\t%d\n" % len(obj.data.vertices))
    for v in obj.data.vertices:
        for g in v.groups:
            if g.weight > 0:
                out.write("%d\t%s\t%.9g\n" % (v.index, names[g.group], g.weight))
    out.write("# time_s\t%.6f\n" % t)
    out.write("# cpu_s\t%.6f\n" % cpu)
