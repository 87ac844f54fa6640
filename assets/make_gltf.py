#!/usr/bin/env python3
"""glTF 2.0 test models for Shadetree's glTF loader, every byte generated here.

    python assets/make_gltf.py --out DIR [--only NAME]... [--check]

NAME is a key of MODELS (e.g. sphere.glb) or "bad". Without --only every model is
written to DIR and the bad ones to DIR/bad. --check validates what was written.

Tests import the module:

    paths = make_gltf.write_all(out)            # every good model, plus its .bin and .png files
    bad = make_gltf.write_bad_models(out)       # {name: (path, expected error substring)}, in out/bad
    make_gltf.hierarchy_world_positions()       # {node name: world-space centre} for hierarchy.gltf
    make_gltf.validate(path)                    # statistics; ValueError naming the faulty object

Units are metres, +Y up, right-handed; cameras look down their node's -Z.
"""

import argparse
import json
import struct
import zlib
from pathlib import Path

import numpy as np

GENERATOR = "Shadetree make_gltf.py"

ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = 4, 5, 6
LINEAR, LINEAR_MIPMAP_LINEAR, REPEAT = 9729, 9987, 10497

DTYPES = {5120: "i1", 5121: "u1", 5122: "<i2", 5123: "<u2", 5125: "<u4", 5126: "<f4"}
COMPONENT_TYPES = {np.dtype(v): k for k, v in DTYPES.items()}
TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4", 16: "MAT4"}
WIDTHS = {v: k for k, v in TYPES.items()}

GLB_MAGIC, GLB_JSON, GLB_BIN = b"glTF", 0x4E4F534A, 0x004E4942
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

# Direction the sphere scene's sunlight comes from (it travels the opposite way).
SPHERE_LIGHT_FROM = (-1.0, 1.0, 1.0)

# portrait_camera.gltf / landscape_camera.gltf: where the two objects sit.
CAMERA_SCENE = {"red_cube": (-1.0, 0.0, 0.0), "blue_sphere": (0.0, 1.0, 0.0)}
CAMERA_YFOV = 0.8
CAMERA_ASPECTS = {"portrait_camera.gltf": 0.75, "landscape_camera.gltf": 1.5}


# ---------------------------------------------------------------- math

def normalize(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def quat_axis_angle(axis, angle):
    """glTF quaternion [x, y, z, w]."""
    axis = normalize(axis)
    return [*(axis * np.sin(angle / 2)), np.cos(angle / 2)]


def quat_from_to(a, b):
    """Shortest rotation taking unit vector a to unit vector b (not for b == -a)."""
    a, b = normalize(a), normalize(b)
    q = np.append(np.cross(a, b), 1.0 + a @ b)
    return [float(x) + 0.0 for x in normalize(q)]  # + 0.0 turns -0.0 into 0.0


def light_rotation(from_dir):
    """Node rotation for a light whose -Z travels away from from_dir."""
    return quat_from_to((0, 0, -1), -normalize(from_dir))


def rotation_matrix(axis, angle):
    """4x4 rotation by Rodrigues' formula; deliberately not via quaternions."""
    x, y, z = normalize(axis)
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    m = np.eye(4)
    m[:3, :3] = np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k
    return m


def translation_matrix(t):
    m = np.eye(4)
    m[:3, 3] = t
    return m


def scale_matrix(s):
    return np.diag([*np.broadcast_to(s, 3), 1.0])


def quat_rotate(q, v):
    x, y, z, w = q
    u = np.array([x, y, z])
    return v + 2 * np.cross(u, np.cross(u, v) + w * np.asarray(v, float))


# ---------------------------------------------------------------- geometry

def uv_sphere(radius=1.0, segments=64, rings=32):
    """(positions, normals, uvs, indices); u runs west to east with the seam at -Z, v = 0 at the north pole."""
    uu, vv = np.meshgrid(np.linspace(0, 1, segments + 1), np.linspace(0, 1, rings + 1))
    theta, phi = 2 * np.pi * uu, np.pi * vv
    n = np.stack([-np.sin(phi) * np.sin(theta), np.cos(phi), -np.sin(phi) * np.cos(theta)], -1).reshape(-1, 3)
    uv = np.stack([uu, vv], -1).reshape(-1, 2)
    tris = []
    for j in range(rings):
        for i in range(segments):
            a = j * (segments + 1) + i
            b, c, d = a + segments + 1, a + segments + 2, a + 1
            if j != rings - 1:  # the south pole row's first triangle has no area
                tris.append((a, b, c))
            if j != 0:
                tris.append((a, c, d))
    return f32(n * radius), f32(n), f32(uv), np.array(tris, np.uint32).ravel()


def cube(size=1.0):
    """24 vertices, flat normals, one UV square per face."""
    pos, nrm, uv = [], [], []
    for n in np.vstack([np.eye(3), -np.eye(3)]):
        v = np.array([0.0, 0, 1]) if n[1] else np.array([0.0, 1, 0])
        u = np.cross(v, n)
        for s, t in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            pos.append((n + s * u + t * v) * size / 2)
            nrm.append(n)
            uv.append(((s + 1) / 2, (1 - t) / 2))
    idx = [4 * f + k for f in range(6) for k in (0, 1, 2, 0, 2, 3)]
    return f32(pos), f32(nrm), f32(uv), np.array(idx, np.uint16)


def quad(size=1.0):
    """XY-plane square facing +Z; UV (0, 0) at the top left as glTF images have it."""
    h = size / 2
    pos = f32([(-h, -h, 0), (h, -h, 0), (h, h, 0), (-h, h, 0)])
    nrm = f32([(0, 0, 1)] * 4)
    tan = f32([(1, 0, 0, 1)] * 4)
    uv = f32([(0, 1), (1, 1), (1, 0), (0, 0)])
    return pos, nrm, tan, uv, np.array([0, 1, 2, 0, 2, 3], np.uint16)


def strip_ribbon(width, height, columns, centre):
    """Vertices in TRIANGLE_STRIP order (top, bottom, top, ...) so every triangle faces +Z."""
    xs = np.linspace(-width / 2, width / 2, columns)
    pos = [(x, y, 0) for x in xs for y in (height / 2, -height / 2)]
    return f32(np.array(pos) + centre), f32([(0, 0, 1)] * len(pos))


def fan_disc(radius, sides, centre):
    """Centre then the rim counter-clockwise, closed, for TRIANGLE_FAN."""
    a = np.linspace(0, 2 * np.pi, sides + 1)
    pos = np.vstack([[0, 0, 0], np.stack([np.cos(a), np.sin(a), 0 * a], -1) * radius])
    return f32(pos + centre), f32([(0, 0, 1)] * len(pos))


def tetrahedron(size, centre):
    """Non-indexed, three vertices per face, flat normals pointing outwards."""
    v = np.array([(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)], float) * size / 2
    pos, nrm = [], []
    for f in ((1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)):
        p = v[list(f)]
        n = normalize(np.cross(p[1] - p[0], p[2] - p[0]))
        if n @ p.mean(0) < 0:  # make every face counter-clockwise seen from outside
            p, n = p[::-1], -n
        pos += list(p)
        nrm += [n] * 3
    return f32(np.array(pos) + centre), f32(nrm)


def f32(a):
    return np.ascontiguousarray(a, np.float32)


# ---------------------------------------------------------------- images

def png_bytes(pixels):
    """8-bit RGB or RGBA, one IDAT, filter type 0 on every row."""
    h, w, c = pixels.shape
    raw = b"".join(b"\0" + row.tobytes() for row in np.ascontiguousarray(pixels, np.uint8))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))

    header = struct.pack(">IIBBBBB", w, h, 8, {3: 2, 4: 6}[c], 0, 0, 0)
    return PNG_SIGNATURE + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def to_u8(a):
    return np.clip(np.round(np.asarray(a) * 255), 0, 255).astype(np.uint8)


def pixel_grid(size):
    """Pixel centres (x right, y down) in pixels."""
    y, x = np.mgrid[0:size, 0:size] + 0.5
    return x, y


def checker_image(size=64, squares=8):
    x, y = pixel_grid(size)
    on = ((x // (size // squares) + y // (size // squares)) % 2 == 0)[..., None]
    return np.where(on, np.uint8([235, 225, 200]), np.uint8([40, 70, 150]))


def metal_rough_image(size=64):
    """G = roughness, B = metallic: the left half polished metal, the right half rough dielectric."""
    img = np.zeros((size, size, 3), np.uint8)
    img[..., 0] = 255  # R is unused; white keeps it neutral for loaders that pack occlusion there
    img[:, : size // 2, 1], img[:, : size // 2, 2] = to_u8(0.25), 255
    img[:, size // 2:, 1], img[:, size // 2:, 2] = 255, 0
    return img


def bump_normal_image(size=128, bumps=4, radius=12.0, height=6.0):
    """Tangent-space normals (+X along u, +Y towards the image's top) of raised round bumps."""
    x, y = pixel_grid(size)
    cell = size / bumps
    dx = x % cell - cell / 2
    dy = -(y % cell - cell / 2)
    f = np.clip(1 - (dx * dx + dy * dy) / radius ** 2, 0, None)  # h = height * f^2
    n = np.stack([4 * height * f * dx / radius ** 2, 4 * height * f * dy / radius ** 2, np.ones_like(f)], -1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return to_u8(n * 0.5 + 0.5)


def occlusion_image(size=64):
    """R (copied to G, B): 1 in the middle, down to 0.35 at the edges."""
    x, y = pixel_grid(size)
    edge = np.minimum(np.minimum(x, size - x), np.minimum(y, size - y)) / size
    occ = 0.35 + 0.65 * np.clip(edge / 0.2, 0, 1)
    return np.repeat(to_u8(occ)[..., None], 3, -1)


def emissive_image(size=64):
    """Black with a bright square in the top-left corner, inset so REPEAT filtering does not wrap it."""
    img = np.zeros((size, size, 3), np.uint8)
    img[4:16, 4:16] = (255, 220, 120)
    return img


def hole_image(size=64, radius=0.35):
    """Opaque green RGBA with a transparent circle; the colour is the same inside so filtering adds no fringe."""
    x, y = pixel_grid(size)
    img = np.zeros((size, size, 4), np.uint8)
    img[..., :3] = (60, 170, 80)
    img[..., 3] = np.where(np.hypot(x - size / 2, y - size / 2) < radius * size, 0, 255)
    return img


# ---------------------------------------------------------------- writer

class Builder:
    """One glTF document with a single buffer."""

    def __init__(self):
        self.doc = {"asset": {"version": "2.0", "generator": GENERATOR}, "scene": 0, "scenes": [{"nodes": []}]}
        self.bin = bytearray()
        self.files = {}  # extra files (images) to write beside the document

    def add(self, key, item):
        items = self.doc.setdefault(key, [])
        items.append(item)
        return len(items) - 1

    def view(self, data, target=None, stride=None):
        self.bin += bytes(-len(self.bin) % 4)  # 4-byte alignment suits every component type
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride:
            view["byteStride"] = stride
        if target:
            view["target"] = target
        self.bin += data
        return self.add("bufferViews", view)

    def accessor(self, view, array, offset=0, bounds=False):
        array = array.reshape(len(array), -1)
        acc = {"bufferView": view, "componentType": COMPONENT_TYPES[array.dtype],
               "count": len(array), "type": TYPES[array.shape[1]]}
        if offset:
            acc["byteOffset"] = offset
        if bounds:  # nan-aware so a deliberately broken file still has valid JSON
            acc["min"] = [float(v) for v in np.nanmin(array, 0)]
            acc["max"] = [float(v) for v in np.nanmax(array, 0)]
        return self.add("accessors", acc)

    def attributes(self, attrs):
        """Tightly packed, one bufferView per attribute."""
        return {name: self.accessor(self.view(a.tobytes(), ARRAY_BUFFER), a, bounds=name == "POSITION")
                for name, a in attrs.items()}

    def interleaved(self, attrs):
        """One bufferView, the (float) attributes side by side in each vertex."""
        arrays = [a.reshape(len(a), -1) for a in attrs.values()]
        stride = sum(a.shape[1] * 4 for a in arrays)
        view = self.view(np.hstack(arrays).astype(np.float32).tobytes(), ARRAY_BUFFER, stride)
        result, offset = {}, 0
        for name, a in zip(attrs, arrays):
            result[name] = self.accessor(view, a, offset, bounds=name == "POSITION")
            offset += a.shape[1] * 4
        return result

    def indices(self, idx, dtype=np.uint16):
        idx = np.asarray(idx, dtype)
        return self.accessor(self.view(idx.tobytes(), ELEMENT_ARRAY_BUFFER), idx)

    def mesh(self, name, *primitives):
        return self.add("meshes", {"name": name, "primitives": list(primitives)})

    def material(self, name, base=(1, 1, 1, 1), metallic=1.0, roughness=1.0, pbr=None, **extra):
        """pbr: more pbrMetallicRoughness fields (textures); extra: material fields."""
        pbr = {"baseColorFactor": [float(c) for c in base], "metallicFactor": float(metallic),
               "roughnessFactor": float(roughness), **(pbr or {})}
        return self.add("materials", {"name": name, "pbrMetallicRoughness": pbr, **extra})

    def texture(self, uri, pixels):
        if "samplers" not in self.doc:
            self.add("samplers", {"magFilter": LINEAR, "minFilter": LINEAR_MIPMAP_LINEAR,
                                  "wrapS": REPEAT, "wrapT": REPEAT})
        self.files[uri] = png_bytes(pixels)
        image = self.add("images", {"uri": uri})
        return self.add("textures", {"sampler": 0, "source": image})

    def node(self, parent=None, **fields):
        index = self.add("nodes", fields)
        if parent is None:
            self.doc["scenes"][0]["nodes"].append(index)
        else:
            self.doc["nodes"][parent].setdefault("children", []).append(index)
        return index

    def camera(self, name, yfov, aspect, znear=0.1, zfar=100.0, **node):
        persp = {"yfov": yfov, "aspectRatio": aspect, "znear": znear}
        if zfar is not None:
            persp["zfar"] = zfar
        camera = self.add("cameras", {"name": name, "type": "perspective", "perspective": persp})
        return self.node(name=name, camera=camera, **node)

    def light(self, name, kind, intensity, color=(1.0, 1.0, 1.0), **node):
        """KHR_lights_punctual: directional in lux, point in candela."""
        ext = self.doc.setdefault("extensions", {}).setdefault("KHR_lights_punctual", {"lights": []})
        ext["lights"].append({"name": name, "type": kind, "color": list(color), "intensity": intensity})
        used = self.doc.setdefault("extensionsUsed", [])
        if "KHR_lights_punctual" not in used:
            used.append("KHR_lights_punctual")
        return self.node(name=name, extensions={"KHR_lights_punctual": {"light": len(ext["lights"]) - 1}}, **node)

    def finished(self, buffer):
        doc = dict(self.doc)
        if self.bin:
            doc["buffers"] = [buffer]
        return doc

    def write_gltf(self, path, write_bin=True):
        path = Path(path)
        bin_path = path.with_suffix(".bin")
        doc = self.finished({"uri": bin_path.name, "byteLength": len(self.bin)})
        path.write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n")
        written = [path]
        if write_bin and self.bin:
            bin_path.write_bytes(self.bin)
            written.append(bin_path)
        return written + self.write_files(path.parent)

    def glb_bytes(self):
        doc = json.dumps(self.finished({"byteLength": len(self.bin)}), separators=(",", ":"), allow_nan=False)
        js = doc.encode()
        js += b" " * (-len(js) % 4)
        chunks = struct.pack("<II", len(js), GLB_JSON) + js
        if self.bin:
            data = bytes(self.bin) + bytes(-len(self.bin) % 4)
            chunks += struct.pack("<II", len(data), GLB_BIN) + data
        return struct.pack("<4sII", GLB_MAGIC, 2, 12 + len(chunks)) + chunks

    def write_glb(self, path):
        path = Path(path)
        path.write_bytes(self.glb_bytes())
        return [path] + self.write_files(path.parent)

    def write_files(self, folder):
        written = []
        for uri, data in self.files.items():
            (folder / uri).write_bytes(data)
            written.append(folder / uri)
        return written


# ---------------------------------------------------------------- models

def sphere_builder():
    b = Builder()
    pos, nrm, uv, idx = uv_sphere(1.0, 64, 32)
    attrs = b.interleaved({"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": uv})
    mat = b.material("terracotta", (0.8, 0.3, 0.2, 1), metallic=0, roughness=0.5)
    mesh = b.mesh("sphere", {"attributes": attrs, "indices": b.indices(idx), "material": mat})
    b.node(name="sphere", mesh=mesh)
    b.camera("camera", 0.6, 4 / 3, translation=[0.0, 0.0, 4.0])
    b.light("sun", "directional", 3.0, rotation=light_rotation(SPHERE_LIGHT_FROM))
    return b


def write_sphere_glb(out):
    return sphere_builder().write_glb(Path(out) / "sphere.glb")


def write_sphere_gltf(out):
    return sphere_builder().write_gltf(Path(out) / "sphere.gltf")


def write_metal_rough_grid(out):
    """5x5 spheres: metallic 0..1 along +X, roughness 0.05..1 along +Y."""
    b = Builder()
    pos, nrm, _, idx = uv_sphere(0.4, 48, 24)
    attrs = b.attributes({"POSITION": pos, "NORMAL": nrm})
    indices = b.indices(idx, np.uint32)
    for j in range(5):
        for i in range(5):
            metallic, roughness = i / 4, max(j / 4, 0.05)
            name = f"metal_{metallic:.2f}_rough_{roughness:.2f}"
            mat = b.material(name, (0.9, 0.7, 0.3, 1), metallic, roughness)
            mesh = b.mesh(name, {"attributes": attrs, "indices": indices, "material": mat})
            b.node(name=name, mesh=mesh, translation=[i - 2.0, j - 2.0, 0.0])
    b.camera("camera", 0.7, 1.0, translation=[0.0, 0.0, 8.0])
    b.light("lamp", "point", 40.0, translation=[0.0, 0.0, 4.0])
    b.light("sun", "directional", 1.0, rotation=light_rotation((1, 1, 1)))
    return b.write_gltf(Path(out) / "metal_rough_grid.gltf")


def write_textured_quad(out, tangents=True):
    """2x2 m quad with every texture slot; the emissive square lands in the upper-left corner (-X, +Y)."""
    b = Builder()
    pos, nrm, tan, uv, idx = quad(2.0)
    attrs = {"POSITION": pos, "NORMAL": nrm, "TANGENT": tan, "TEXCOORD_0": uv}
    if not tangents:
        del attrs["TANGENT"]
    mat = b.material(
        "textured",
        pbr={"baseColorTexture": {"index": b.texture("quad_basecolor.png", checker_image())},
             "metallicRoughnessTexture": {"index": b.texture("quad_metalrough.png", metal_rough_image())}},
        normalTexture={"index": b.texture("quad_normal.png", bump_normal_image()), "scale": 1.0},
        occlusionTexture={"index": b.texture("quad_occlusion.png", occlusion_image()), "strength": 1.0},
        emissiveTexture={"index": b.texture("quad_emissive.png", emissive_image())},
        emissiveFactor=[1.0, 1.0, 1.0])
    mesh = b.mesh("quad", {"attributes": b.attributes(attrs), "indices": b.indices(idx), "material": mat})
    b.node(name="quad", mesh=mesh)
    b.camera("camera", 0.8, 1.0, translation=[0.0, 0.0, 3.5])
    b.light("lamp", "point", 8.0, translation=[0.5, 0.5, 2.0])
    name = "textured_quad.gltf" if tangents else "textured_quad_notangent.gltf"
    return b.write_gltf(Path(out) / name)


def write_alpha(out):
    """Grey backdrop, a MASK quad with a round hole (seen from its back, hence doubleSided) and a BLEND quad."""
    b = Builder()
    pos, nrm, _, uv, idx = quad(1.0)
    attrs = b.attributes({"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": uv})
    indices = b.indices(idx)
    grey = b.material("backdrop", (0.5, 0.5, 0.5, 1), 0, 0.8, alphaMode="OPAQUE", doubleSided=False)
    mask = b.material("mask", metallic=0, roughness=0.6,
                      pbr={"baseColorTexture": {"index": b.texture("alpha_hole.png", hole_image())}},
                      alphaMode="MASK", alphaCutoff=0.5, doubleSided=True)
    blend = b.material("blend", (1, 0, 0, 0.4), 0, 0.4, alphaMode="BLEND", doubleSided=False)
    for name, mat, fields in (
            ("backdrop", grey, {"translation": [0.0, 0.0, -1.0], "scale": [4.0, 4.0, 1.0]}),
            ("mask", mask, {"translation": [-0.4, 0.0, 0.0], "scale": [1.2, 1.2, 1.0],
                            "rotation": quat_axis_angle((0, 1, 0), np.pi)}),
            ("blend", blend, {"translation": [0.4, 0.0, 0.5], "scale": [1.2, 1.2, 1.0]})):
        mesh = b.mesh(name, {"attributes": attrs, "indices": indices, "material": mat})
        b.node(name=name, mesh=mesh, **fields)
    b.camera("camera", 0.8, 4 / 3, translation=[0.0, 0.0, 4.0])
    b.light("sun", "directional", 3.0, rotation=light_rotation((0.3, 0.5, 1)))
    return b.write_gltf(Path(out) / "alpha.gltf")


# Each level: TRS as (translation, (axis, angle), scale), or a matrix built from the same pieces.
HIERARCHY = {
    "root": dict(parent=None, translation=(-1.0, 0.25, 0.0), rotation=((0, 0, 1), np.radians(30)),
                 scale=(1.0, 2.0, 1.0)),
    "child": dict(parent="root", matrix=True, translation=(1.5, 0.5, 0.0),
                  rotation=((0, 1, 0), np.radians(45)), scale=(0.8, 0.8, 0.8)),
    "grandchild": dict(parent="child", translation=(1.0, 0.0, 0.0), rotation=((1, 0, 0), np.radians(60)),
                       scale=(0.75, 0.75, 0.75)),
    "primitives": dict(parent=None, translation=(0.0, -1.5, 0.0), rotation=((0, 1, 0), 0.0), scale=(1, 1, 1)),
}


def local_matrix(spec):
    axis, angle = spec["rotation"]
    return translation_matrix(spec["translation"]) @ rotation_matrix(axis, angle) @ scale_matrix(spec["scale"])


def hierarchy_world_matrices():
    """{node name: 4x4 world matrix} of hierarchy.gltf's nodes."""
    world = {}
    for name, spec in HIERARCHY.items():  # parents come first
        parent = world[spec["parent"]] if spec["parent"] else np.eye(4)
        world[name] = parent @ local_matrix(spec)
    return world


def hierarchy_world_positions():
    """{node name: world-space centre of its mesh}; every mesh is centred on its node's origin."""
    return {name: m[:3, 3].copy() for name, m in hierarchy_world_matrices().items()}


def write_hierarchy(out):
    """Three nested cubes (TRS, matrix, TRS) and a mesh of a strip, a fan and a non-indexed list."""
    b = Builder()
    pos, nrm, uv, idx = cube(0.5)
    attrs = b.attributes({"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": uv})
    indices = b.indices(idx)
    colours = {"root": (0.8, 0.15, 0.1, 1), "child": (0.15, 0.7, 0.2, 1), "grandchild": (0.15, 0.3, 0.85, 1)}
    nodes = {}
    for name, spec in HIERARCHY.items():
        if name == "primitives":
            mesh = primitives_mesh(b)
        else:
            mat = b.material(name, colours[name], 0, 0.5)
            mesh = b.mesh(name, {"attributes": attrs, "indices": indices, "material": mat})
        if spec.get("matrix"):
            fields = {"matrix": [float(v) for v in local_matrix(spec).flatten(order="F")]}  # column-major
        else:
            (axis, angle), t, s = spec["rotation"], spec["translation"], spec["scale"]
            fields = {"translation": [float(v) for v in t], "rotation": quat_axis_angle(axis, angle),
                      "scale": [float(v) for v in s]}
        parent = nodes[spec["parent"]] if spec["parent"] else None
        nodes[name] = b.node(parent, name=name, mesh=mesh, **fields)
    b.camera("camera", 0.7, 4 / 3, zfar=None, translation=[0.0, 0.3, 7.0])  # infinite projection
    b.light("sun", "directional", 3.0, rotation=light_rotation((-0.5, 1, 1)))
    return b.write_gltf(Path(out) / "hierarchy.gltf")


def primitives_mesh(b):
    strip_pos, strip_nrm = strip_ribbon(0.8, 0.5, 5, (-1.2, 0, 0))
    fan_pos, fan_nrm = fan_disc(0.35, 6, (0, 0, 0))
    tet_pos, tet_nrm = tetrahedron(0.5, (1.2, 0, 0))
    strip = {"attributes": b.attributes({"POSITION": strip_pos, "NORMAL": strip_nrm}),
             "indices": b.indices(np.arange(len(strip_pos))), "mode": TRIANGLE_STRIP,
             "material": b.material("strip", (0.9, 0.8, 0.2, 1), 0, 0.5)}
    fan = {"attributes": b.attributes({"POSITION": fan_pos, "NORMAL": fan_nrm}),
           "indices": b.indices(np.arange(len(fan_pos)), np.uint32), "mode": TRIANGLE_FAN,
           "material": b.material("fan", (0.2, 0.8, 0.9, 1), 0, 0.5)}
    tet = {"attributes": b.attributes({"POSITION": tet_pos, "NORMAL": tet_nrm}), "mode": TRIANGLES,
           "material": b.material("tetrahedron", (0.8, 0.3, 0.8, 1), 0, 0.5)}
    return b.mesh("primitives", strip, fan, tet)


def write_camera_scene(out, filename):
    """Red cube on the left, blue sphere above: they must stay there whatever the aspect."""
    b = Builder()
    shapes = {"red_cube": (cube(0.6), (0.8, 0.1, 0.1, 1)), "blue_sphere": (uv_sphere(0.3, 32, 16), (0.1, 0.2, 0.8, 1))}
    for name, ((pos, nrm, _, idx), colour) in shapes.items():
        mesh = b.mesh(name, {"attributes": b.attributes({"POSITION": pos, "NORMAL": nrm}),
                             "indices": b.indices(idx), "material": b.material(name, colour, 0, 0.5)})
        b.node(name=name, mesh=mesh, translation=list(CAMERA_SCENE[name]))
    b.camera("camera", CAMERA_YFOV, CAMERA_ASPECTS[filename], translation=[0.0, 0.0, 5.0])
    b.light("sun", "directional", 3.0, rotation=light_rotation((0.5, 1, 1)))
    return b.write_gltf(Path(out) / filename)


MODELS = {
    "sphere.glb": write_sphere_glb,
    "sphere.gltf": write_sphere_gltf,
    "metal_rough_grid.gltf": write_metal_rough_grid,
    "textured_quad.gltf": write_textured_quad,
    "textured_quad_notangent.gltf": lambda out: write_textured_quad(out, tangents=False),
    "alpha.gltf": write_alpha,
    "hierarchy.gltf": write_hierarchy,
    "portrait_camera.gltf": lambda out: write_camera_scene(out, "portrait_camera.gltf"),
    "landscape_camera.gltf": lambda out: write_camera_scene(out, "landscape_camera.gltf"),
}


def write_all(out):
    """Every good model; returns the paths of all files written."""
    Path(out).mkdir(parents=True, exist_ok=True)
    return list(dict.fromkeys(p for write in MODELS.values() for p in write(out)))  # the quads share PNGs


# ---------------------------------------------------------------- bad models

def triangle_builder(positions=None):
    """One triangle: bufferViews[0] its indices, bufferViews[1] its positions."""
    b = Builder()
    indices = b.indices([0, 1, 2])
    pos = f32([(0, 0, 0), (1, 0, 0), (0, 1, 0)] if positions is None else positions)
    b.mesh("triangle", {"attributes": b.attributes({"POSITION": pos}), "indices": indices})
    b.node(name="triangle", mesh=0)
    return b


def write_bad_models(out):
    """Broken files in out/bad; returns {name: (path, substring the loader's error should contain)}."""
    bad = Path(out) / "bad"
    bad.mkdir(parents=True, exist_ok=True)
    result = {}

    glb = sphere_builder().glb_bytes()
    (json_length,) = struct.unpack_from("<I", glb, 12)
    bin_start = 12 + 8 + json_length + 8
    (bin_length,) = struct.unpack_from("<I", glb, bin_start - 8)
    path = bad / "truncated.glb"
    path.write_bytes(glb[: bin_start + bin_length // 2])
    result["truncated.glb"] = (path, "truncated")

    b = triangle_builder()
    b.doc["bufferViews"][1]["byteLength"] += 64
    result["bufferview_out_of_range.gltf"] = (b.write_gltf(bad / "bufferview_out_of_range.gltf")[0],
                                              "bufferViews[1]")

    b = triangle_builder()
    b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = b.attributes(
        {"TEXCOORD_0": f32([(0, 1), (1, 1), (0, 0)])})["TEXCOORD_0"]
    b.add("images", {"uri": "no_such_image.png"})
    b.add("textures", {"source": 0})
    b.material("missing", pbr={"baseColorTexture": {"index": 0}})
    b.doc["meshes"][0]["primitives"][0]["material"] = 0
    result["missing_texture.gltf"] = (b.write_gltf(bad / "missing_texture.gltf")[0], "images[0]")

    path = triangle_builder().write_gltf(bad / "missing_buffer.gltf", write_bin=False)[0]
    result["missing_buffer.gltf"] = (path, "buffers[0]")

    b = triangle_builder([(0, 0, 0), (1, np.nan, 0), (0, 1, 0)])
    result["nan_position.gltf"] = (b.write_gltf(bad / "nan_position.gltf")[0],
                                   "meshes[0].primitives[0].attributes.POSITION")

    b = triangle_builder()
    b.doc["extensionsUsed"] = ["KHR_draco_mesh_compression"]
    b.doc["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    result["required_extension.gltf"] = (b.write_gltf(bad / "required_extension.gltf")[0],
                                         "KHR_draco_mesh_compression")
    return result


# ---------------------------------------------------------------- reading back

def read_gltf(path):
    """(document, [buffer bytes]) of a .gltf or .glb, checking the GLB container on the way."""
    path = Path(path)
    data = path.read_bytes()
    bin_chunk = None
    if data[:4] == GLB_MAGIC:
        if len(data) < 12:
            raise ValueError("GLB header truncated")
        _, version, length = struct.unpack_from("<4sII", data)
        if version != 2:
            raise ValueError(f"GLB version {version}")
        if length != len(data):
            raise ValueError(f"GLB truncated: header says {length} bytes, file has {len(data)}")
        chunks, offset = [], 12
        while offset < length:
            if offset + 8 > length:
                raise ValueError("GLB chunk header truncated")
            size, kind = struct.unpack_from("<II", data, offset)
            if size % 4 or offset + 8 + size > length:
                raise ValueError(f"GLB chunk at byte {offset} misaligned or truncated")
            chunks.append((kind, data[offset + 8: offset + 8 + size]))
            offset += 8 + size
        if not chunks or chunks[0][0] != GLB_JSON:
            raise ValueError("GLB: first chunk is not JSON")
        doc = json.loads(chunks[0][1].rstrip(b" "))
        if len(chunks) > 1 and chunks[1][0] == GLB_BIN:
            bin_chunk = chunks[1][1]
    else:
        doc = json.loads(data)
    buffers = []
    for i, buf in enumerate(doc.get("buffers", [])):
        if "uri" in buf:
            file = path.parent / buf["uri"]
            if not file.is_file():
                raise ValueError(f"buffers[{i}]: {buf['uri']} not found")
            content = file.read_bytes()
        elif i == 0 and bin_chunk is not None:
            content = bin_chunk
            if not 0 <= len(content) - buf["byteLength"] <= 3:
                raise ValueError(f"buffers[0]: BIN chunk of {len(content)} bytes for byteLength {buf['byteLength']}")
        else:
            raise ValueError(f"buffers[{i}]: no data")
        if len(content) < buf["byteLength"]:
            raise ValueError(f"buffers[{i}]: {len(content)} bytes, byteLength {buf['byteLength']}")
        buffers.append(content)
    return doc, buffers


def read_accessor(doc, buffers, index):
    """An accessor's elements as a (count, width) array, bounds checked."""
    acc = doc["accessors"][index]
    view_index = acc["bufferView"]
    view = doc["bufferViews"][view_index]
    dtype = np.dtype(DTYPES[acc["componentType"]])
    width = WIDTHS[acc["type"]]
    element = dtype.itemsize * width
    stride = view.get("byteStride", element)
    offset = acc.get("byteOffset", 0)
    end = offset + stride * (acc["count"] - 1) + element
    if end > view["byteLength"]:
        raise ValueError(f"accessors[{index}]: ends at byte {end} of bufferViews[{view_index}] "
                         f"({view['byteLength']} bytes)")
    start = view.get("byteOffset", 0) + offset
    if start % dtype.itemsize or stride % dtype.itemsize:
        raise ValueError(f"accessors[{index}]: misaligned")
    return np.ndarray((acc["count"], width), dtype, buffers[view["buffer"]], start,
                      (stride, dtype.itemsize)).copy()


def primitive_triangles(indices, mode):
    """Vertex indices of each triangle, in the winding glTF gives it."""
    n = len(indices)
    if mode == TRIANGLES:
        if n % 3:
            raise ValueError(f"{n} vertices for TRIANGLES")
        return indices.reshape(-1, 3)
    if n < 3:
        raise ValueError(f"{n} vertices for mode {mode}")
    i = np.arange(n - 2)
    if mode == TRIANGLE_STRIP:
        return np.stack([indices[i], indices[i + 1 + i % 2], indices[i + 2 - i % 2]], 1)
    if mode == TRIANGLE_FAN:
        return np.stack([indices[i + 1], indices[i + 2], np.full(n - 2, indices[0])], 1)
    raise ValueError(f"mode {mode} is not a triangle mode")


def validate(path):
    """Structural checks of a model; returns counts, raises ValueError naming the faulty object."""
    path = Path(path)
    doc, buffers = read_gltf(path)
    if doc.get("asset", {}).get("version") != "2.0":
        raise ValueError("asset.version is not 2.0")
    for ext in doc.get("extensionsRequired", []):
        if ext not in doc.get("extensionsUsed", []):
            raise ValueError(f"extensionsRequired {ext} is not in extensionsUsed")
        raise ValueError(f"extensionsRequired: {ext} is not supported")
    for i, view in enumerate(doc.get("bufferViews", [])):
        end = view.get("byteOffset", 0) + view["byteLength"]
        if end > len(buffers[view["buffer"]]) or end > doc["buffers"][view["buffer"]]["byteLength"]:
            raise ValueError(f"bufferViews[{i}]: ends at byte {end}, past buffers[{view['buffer']}]")
        stride = view.get("byteStride")
        if stride is not None and (stride % 4 or not 4 <= stride <= 252):
            raise ValueError(f"bufferViews[{i}]: byteStride {stride}")
    accessors = [read_accessor(doc, buffers, i) for i in range(len(doc.get("accessors", [])))]
    for i, image in enumerate(doc.get("images", [])):
        file = path.parent / image["uri"]
        if not file.is_file() or file.read_bytes()[:8] != PNG_SIGNATURE:
            raise ValueError(f"images[{i}]: {image['uri']} is not a PNG file")
    stats = {"vertices": 0, "indices": 0, "triangles": 0, "primitives": 0}
    for m, mesh in enumerate(doc.get("meshes", [])):
        for p, prim in enumerate(mesh["primitives"]):
            where = f"meshes[{m}].primitives[{p}]"
            attrs = {name: accessors[a] for name, a in prim["attributes"].items()}
            counts = {len(a) for a in attrs.values()}
            if len(counts) != 1:
                raise ValueError(f"{where}: attributes of different counts {counts}")
            pos = attrs["POSITION"]
            acc = doc["accessors"][prim["attributes"]["POSITION"]]
            if not np.isfinite(pos).all():
                raise ValueError(f"{where}.attributes.POSITION: not finite")
            if acc.get("min") != [float(v) for v in pos.min(0)] or acc.get("max") != [float(v) for v in pos.max(0)]:
                raise ValueError(f"{where}.attributes.POSITION: min/max do not match the data")
            if "NORMAL" in attrs and not np.allclose(np.linalg.norm(attrs["NORMAL"], axis=1), 1, atol=1e-5):
                raise ValueError(f"{where}.attributes.NORMAL: not unit length")
            if "TANGENT" in attrs and not np.isin(attrs["TANGENT"][:, 3], (-1, 1)).all():
                raise ValueError(f"{where}.attributes.TANGENT: w is not +-1")
            if "indices" in prim:
                idx = accessors[prim["indices"]].ravel().astype(np.int64)
                if idx.max() >= len(pos):
                    raise ValueError(f"{where}.indices: {idx.max()} past {len(pos)} vertices")
                stats["indices"] += len(idx)
            else:
                idx = np.arange(len(pos))
            tris = primitive_triangles(idx, prim.get("mode", TRIANGLES))
            if "NORMAL" in attrs:  # counter-clockwise front faces must agree with the normals
                p0, p1, p2 = (pos[tris[:, k]].astype(float) for k in range(3))
                face = np.cross(p1 - p0, p2 - p0)
                vertex = sum(attrs["NORMAL"][tris[:, k]] for k in range(3))
                area = np.linalg.norm(face, axis=1) > 1e-12
                if ((face * vertex).sum(1)[area] <= 0).any():
                    raise ValueError(f"{where}: triangles wound against their normals")
            stats["vertices"] += len(pos)
            stats["triangles"] += len(tris)
            stats["primitives"] += 1
    nodes = doc.get("nodes", [])
    parents = {}
    for i, node in enumerate(nodes):
        if "matrix" in node and any(k in node for k in ("translation", "rotation", "scale")):
            raise ValueError(f"nodes[{i}]: both matrix and TRS")
        for c in node.get("children", []):
            if c in parents or c >= len(nodes):
                raise ValueError(f"nodes[{i}]: child {c} invalid or shared")
            parents[c] = i
    for root in doc["scenes"][doc.get("scene", 0)]["nodes"]:
        if root in parents:
            raise ValueError(f"nodes[{root}] is a scene root and a child")
    stats["nodes"] = len(nodes)
    stats["images"] = len(doc.get("images", []))
    return stats


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, type=Path, help="folder to write into")
    parser.add_argument("--only", action="append", choices=[*MODELS, "bad"], help="write just this model")
    parser.add_argument("--check", action="store_true", help="validate what was written")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    names = args.only or [*MODELS, "bad"]
    for name in names:
        if name == "bad":
            for bad_name, (path, expected) in write_bad_models(args.out).items():
                print(path)
                if args.check:
                    try:
                        validate(path)
                    except ValueError as e:
                        if expected not in str(e):
                            raise SystemExit(f"{path}: {e!s} lacks {expected!r}")
                        print(f"  rejected: {e}")
                    else:
                        raise SystemExit(f"{path}: accepted")
            continue
        paths = MODELS[name](args.out)
        print("\n".join(map(str, paths)))
        if args.check:
            print(f"  {validate(paths[0])}")


if __name__ == "__main__":
    main()
