#!/usr/bin/python3
"""The VTK peer of MGR's ray caster: renders a CT with VTK 9.1's vtkGPUVolumeRayCastMapper,
offscreen, on an orbit, and prints one JSON line with the timings. With --mesh, a surface
(a PLY file, e.g. `mgr export` of a shape.mesh) is drawn with the volume by
vtkPolyDataMapper: opaque, or translucent with VTK's depth peeling of geometry and volumes.

Run with Debian's interpreter (python3-vtk9 installs there, not into a pyenv) under Xvfb,
because Debian's VTK 9.1 is built against GLX and needs an X display even offscreen:

    xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 bench/vtk_peer.py \\
        --tf bench/ct_head_tf.yaml --frames 60 --out /tmp/vtk0.png

Settings and how they map to MGR's: docs/bench-vtk.md.
"""
import argparse
import gzip
import json
import math
import re
import sys
import time

import numpy as np
import yaml

# Import VTK module by module rather than `import vtk`: the umbrella module also loads
# vtkIOParallel/MPI, whose object factory silently replaces vtkNrrdReader by vtkPNrrdReader,
# which then fails with "No MPI Controller available". (We read the NRRD ourselves anyway.)
from vtkmodules.vtkCommonCore import vtkVersion, VTK_SHORT
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkColorTransferFunction,
    vtkPolyDataMapper,
    vtkLight,
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)
from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper
from vtkmodules.util import numpy_support
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  registers the OpenGL render window
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  registers the OpenGL GPU mapper

NRRD_TYPES = {
    "int8": "i1", "signed char": "i1", "uint8": "u1", "unsigned char": "u1", "uchar": "u1",
    "int16": "i2", "short": "i2", "signed short": "i2", "short int": "i2",
    "uint16": "u2", "unsigned short": "u2", "ushort": "u2",
    "int32": "i4", "int": "i4", "uint32": "u4", "unsigned int": "u4",
    "float": "f4", "double": "f8",
}


def parse_vector(text):
    """'(0.95,0,0)' -> [0.95, 0.0, 0.0]"""
    return [float(x) for x in text.strip().strip("()").split(",")]


def read_nrrd(path):
    """A tiny reader for attached-data, axis-aligned 3D NRRDs (raw or gzip).

    Returns (array[z, y, x], spacing[3], origin[3]) with world = origin + spacing * index in
    LPS millimetres, the same convention MGR uses. We parse the header ourselves so that
    'space' and the signs of 'space directions' are honoured explicitly: vtkNrrdReader keeps
    only the spacing magnitudes, so a flipped axis would silently mirror the head.
    """
    with open(path, "rb") as f:
        raw = f.read()
    end = raw.find(b"\n\n")
    if not raw.startswith(b"NRRD") or end < 0:
        raise SystemExit(f"{path}: not an NRRD with an attached header")
    fields = {}
    for line in raw[:end].decode("ascii").splitlines()[1:]:
        if line.startswith("#") or ":=" in line:  # comments and key/value pairs
            continue
        key, _, value = line.partition(":")
        fields[key.strip().lower()] = value.strip()
    body = raw[end + 2:]

    sizes = [int(s) for s in fields["sizes"].split()]
    if fields.get("dimension") != "3" or len(sizes) != 3:
        raise SystemExit(f"{path}: only scalar 3D volumes are supported")
    if "data file" in fields or "datafile" in fields:
        raise SystemExit(f"{path}: detached data files are not supported")
    dtype = np.dtype(NRRD_TYPES[fields["type"].lower()])
    if dtype.itemsize > 1:
        dtype = dtype.newbyteorder("<" if fields.get("endian", "little") == "little" else ">")
    encoding = fields.get("encoding", "raw")
    if encoding in ("gzip", "gz"):
        body = gzip.decompress(body)
    elif encoding != "raw":
        raise SystemExit(f"{path}: encoding {encoding} not supported")
    count = sizes[0] * sizes[1] * sizes[2]
    data = np.frombuffer(body, dtype=dtype, count=count).astype(dtype.newbyteorder("="))
    data = data.reshape(sizes[2], sizes[1], sizes[0])  # NRRD: x fastest, like VTK

    directions = [parse_vector(v) for v in re.findall(r"\([^)]*\)", fields["space directions"])]
    origin = np.array(parse_vector(fields.get("space origin", "(0,0,0)")))
    space = fields.get("space", "left-posterior-superior").lower()
    if space in ("right-anterior-superior", "ras"):
        # To LPS: negate x and y of every vector and of the origin.
        flip = np.array([-1.0, -1.0, 1.0])
        directions = [list(np.array(d) * flip) for d in directions]
        origin = origin * flip
    elif space not in ("left-posterior-superior", "lps"):
        raise SystemExit(f"{path}: space '{space}' not supported")

    # vtkImageData with an identity direction is axis-aligned with positive spacing, so index
    # axis i must run along world axis i; a negative direction is handled by flipping the array
    # and moving the origin to the other end.
    spacing = [0.0, 0.0, 0.0]
    for i, d in enumerate(directions):
        d = np.array(d)
        off = np.delete(d, i)
        if np.any(np.abs(off) > 1e-6 * abs(d[i])) or d[i] == 0:
            raise SystemExit(f"{path}: oblique 'space directions' are not supported")
        spacing[i] = abs(d[i])
        if d[i] < 0:
            origin[i] += d[i] * (sizes[i] - 1)
            data = np.flip(data, axis=2 - i)
    return np.ascontiguousarray(data), spacing, list(origin)


def read_transfer_function(path):
    """The `points` of the first node whose type is transfer.function in an MGR scene."""
    with open(path) as f:
        scene = yaml.safe_load(f)
    for name, node in (scene.get("nodes") or {}).items():
        if isinstance(node, dict) and node.get("type") == "transfer.function":
            points = sorted((list(map(float, p)) for p in node["points"]), key=lambda p: p[0])
            if any(len(p) != 5 for p in points):
                raise SystemExit(f"{path}: node {name}: points must be [HU, r, g, b, opacity]")
            return points
    raise SystemExit(f"{path}: no node of type transfer.function")


def camera_position(center, distance, azimuth_deg, elevation_deg):
    """The orbit: azimuth 0 looks at the face (camera anterior, world -y in LPS), azimuth grows
    counter-clockwise seen from above (+z), elevation raises the camera toward +z."""
    az, el = math.radians(azimuth_deg), math.radians(elevation_deg)
    offset = (math.cos(el) * math.sin(az), -math.cos(el) * math.cos(az), math.sin(el))
    return [c + distance * o for c, o in zip(center, offset)]


def add_mesh(renderer, args):
    """The surface as MGR's surface_color + surface_phong fragments shade it (ambient 0.25,
    diffuse 0.75, specular 0.3, power 24, a headlight), both sides lit; translucent meshes are
    depth-peeled with the volume between their layers (VTK 9's volumetric depth peeling)."""
    reader = vtkPLYReader()
    reader.SetFileName(args.mesh)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    p = actor.GetProperty()
    p.SetColor(*[float(c) for c in args.mesh_color.split(",")])
    p.SetOpacity(args.mesh_opacity)
    p.SetAmbient(0.25)
    p.SetDiffuse(0.75)
    p.SetSpecular(0.3)
    p.SetSpecularPower(24.0)
    p.BackfaceCullingOff()
    renderer.AddActor(actor)
    renderer.SetTwoSidedLighting(1)
    if args.mesh_opacity < 1.0:
        renderer.SetUseDepthPeeling(1)
        renderer.SetUseDepthPeelingForVolumes(1)
        renderer.SetMaximumNumberOfPeels(args.peels)
        renderer.SetOcclusionRatio(0.0)  # exact: peel until the limit or nothing is left


def gl_renderer_string(window):
    caps = window.ReportCapabilities() or ""
    match = re.search(r"OpenGL renderer string:\s*(.*)", caps)
    return match.group(1).strip() if match else "unknown"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--volume", default="data/cranium/ct.nrrd")
    ap.add_argument("--tf", required=True, help="MGR scene YAML with a transfer.function node")
    ap.add_argument("--step", type=float, default=0.5, help="sample distance along the ray, mm")
    ap.add_argument("--size", default="512x512", help="WxH")
    ap.add_argument("--frames", type=int, default=60, help="timed frames of the orbit")
    ap.add_argument("--azimuth", type=float, default=0.0, help="azimuth of frame 0, degrees")
    ap.add_argument("--elevation", type=float, default=10.0, help="degrees")
    ap.add_argument("--save-frame", type=int, default=0, help="orbit frame written to --out")
    ap.add_argument("--out", help="PNG path for --save-frame (none: no PNG)")
    ap.add_argument("--per-frame", action="store_true", help="add every frame's ms to the JSON")
    ap.add_argument("--mesh", help="PLY surface drawn with the volume (world mm, LPS)")
    ap.add_argument("--mesh-color", default="0.95,0.92,0.84", help="r,g,b")
    ap.add_argument("--mesh-opacity", type=float, default=1.0, help="below 1: translucent, depth-peeled")
    ap.add_argument("--peels", type=int, default=4, help="depth peels for a translucent mesh")
    ap.add_argument("--no-volume", action="store_true", help="the mesh alone")
    args = ap.parse_args()
    width, height = (int(v) for v in args.size.lower().split("x"))
    if args.frames < 1:
        ap.error("--frames must be at least 1")

    # ---- Data: 16-bit HU, no cast --------------------------------------------------------
    voxels, spacing, origin = read_nrrd(args.volume)
    image = vtkImageData()
    image.SetDimensions(voxels.shape[2], voxels.shape[1], voxels.shape[0])
    image.SetSpacing(spacing)
    image.SetOrigin(origin)
    scalars = numpy_support.numpy_to_vtk(voxels.ravel(), deep=1,
                                         array_type=VTK_SHORT if voxels.dtype == np.int16 else None)
    scalars.SetName("HU")
    image.GetPointData().SetScalars(scalars)

    # ---- Transfer function: piecewise linear, opacity per mm ------------------------------
    color = vtkColorTransferFunction()
    color.SetColorSpaceToRGB()  # interpolate in RGB, as MGR does (VTK's default is also RGB)
    opacity = vtkPiecewiseFunction()
    for hu, r, g, b, a in read_transfer_function(args.tf):
        color.AddRGBPoint(hu, r, g, b)
        opacity.AddPoint(hu, a)
    # Both clamp: below the first / above the last point the end values hold.

    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(1.0)  # TF opacity = opacity accumulated over 1 mm
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    prop.SetAmbient(0.2)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(20.0)

    mapper = vtkGPUVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetBlendModeToComposite()
    mapper.SetAutoAdjustSampleDistances(0)  # a fixed step, also while "interacting"
    mapper.SetSampleDistance(args.step)
    mapper.SetUseJittering(0)  # no random ray offsets: deterministic images for SSIM

    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    renderer = vtkRenderer()
    renderer.SetBackground(0.0, 0.0, 0.0)
    if not args.no_volume:
        renderer.AddVolume(volume)
    if args.mesh:
        add_mesh(renderer, args)
    # One explicit white headlight (at the camera), instead of relying on the automatic light.
    renderer.AutomaticLightCreationOff()
    light = vtkLight()
    light.SetLightTypeToHeadlight()
    light.SetColor(1.0, 1.0, 1.0)
    light.SetIntensity(1.0)
    renderer.AddLight(light)

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)  # MSAA does nothing for a ray cast but costs on llvmpipe
    window.SetAlphaBitPlanes(1)  # depth peeling needs destination alpha
    window.SetSize(width, height)
    window.AddRenderer(renderer)

    # ---- Camera: orbit about the volume centre --------------------------------------------
    bounds = image.GetBounds()  # voxel centres, as MGR's world box
    center = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    radius = 0.5 * math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
    distance = radius / math.sin(math.radians(15.0)) * 1.05
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOff()
    camera.SetViewAngle(30.0)  # vertical field of view

    def render(frame, frames):
        azimuth = args.azimuth + 360.0 * frame / frames
        camera.SetFocalPoint(center)
        camera.SetPosition(camera_position(center, distance, azimuth, args.elevation))
        camera.SetViewUp(0.0, 0.0, 1.0)  # patient superior up
        camera.OrthogonalizeViewUp()
        renderer.ResetCameraClippingRange()
        window.Render()
        # Render() only queues GL commands; glFinish makes the time include the GPU work.
        window.WaitForCompletion()

    # Warm-up: context, shader compile, 3D texture and TF upload. Timed on its own.
    t0 = time.perf_counter()
    render(0, args.frames)
    first_ms = (time.perf_counter() - t0) * 1000.0
    gl_renderer = gl_renderer_string(window)

    # Per-frame times too: on a shared 2-core machine a build next door inflates the mean,
    # while the median and the minimum stay close to the quiet-machine figure.
    per_frame = []
    t0 = time.perf_counter()
    for frame in range(args.frames):
        t = time.perf_counter()
        render(frame, args.frames)
        per_frame.append(time.perf_counter() - t)
    total = time.perf_counter() - t0

    if args.out:
        render(args.save_frame, args.frames)  # after timing, so the readback is not timed
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()  # offscreen: the image is in the back buffer
        grab.Update()
        writer = vtkPNGWriter()
        writer.SetFileName(args.out)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()

    result = {
        "renderer": f"vtk {vtkVersion.GetVTKVersion()} vtkGPUVolumeRayCastMapper ({mapper.GetClassName()})"
                    + (f" + vtkPolyDataMapper, opacity {args.mesh_opacity}" if args.mesh else ""),
        "gl_renderer": gl_renderer,
        "frames": args.frames,
        "fps": round(args.frames / total, 3),
        "ms_per_frame": round(total * 1000.0 / args.frames, 3),
        "first_frame_ms": round(first_ms, 3),
        "step_mm": args.step,
        "size": [width, height],
        # Extras, after the agreed keys: robust to a busy neighbour (see above).
        "ms_per_frame_median": round(float(np.median(per_frame)) * 1000.0, 3),
        "ms_per_frame_min": round(min(per_frame) * 1000.0, 3),
    }
    if args.per_frame:
        result["per_frame_ms"] = [round(t * 1000.0, 1) for t in per_frame]
    print(json.dumps(result))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
