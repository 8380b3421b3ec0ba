# Run by Blender: blender -b --factory-startup --python blender_export.py -- IN.glb OUT.glb
# The anchor of bench_export.sh: imports hanimkit's body.glb (so Blender holds the same mesh,
# armature and action), removes the landmark empties and cameras (Blender samples every
# animated object frame by frame: with the 61 landmark empties parented to bones its export
# took 128 s in a first run), and times Blender's own glTF export of the mesh, skin and
# animation (GLB, Blender's defaults otherwise), once without the animation first. Prints
# "EXPORT_STATIC_SECONDS s" and "EXPORT_SECONDS s".
import sys
import time

import bpy

try:  # Debian's Blender 3.4 importer uses numpy.bool, gone from numpy 1.24
    import numpy
    if not hasattr(numpy, "bool"):
        numpy.bool = bool
except ImportError:
    pass

src, dst = sys.argv[sys.argv.index("--") + 1:][:2]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=src)
for o in list(bpy.data.objects):
    if o.type in ("EMPTY", "CAMERA"):
        bpy.data.objects.remove(o, do_unlink=True)
t0 = time.perf_counter()
bpy.ops.export_scene.gltf(filepath=dst.replace(".glb", "_static.glb"), export_format="GLB",
                          export_skins=True, export_animations=False)
print(f"EXPORT_STATIC_SECONDS {time.perf_counter() - t0:.4f}")
t0 = time.perf_counter()
bpy.ops.export_scene.gltf(filepath=dst, export_format="GLB", export_skins=True,
                          export_animations=True)
print(f"EXPORT_SECONDS {time.perf_counter() - t0:.4f}")
