#!/usr/bin/env python3
"""Writes the seed corpora in fuzz/corpus/ (committed; re-run only to change the seeds).
Small valid inputs of each kind, so the fuzzers start from the formats' real structure."""
import pathlib, shutil, struct, zlib

here = pathlib.Path(__file__).resolve().parent
root = here.parent
corpus = here / "corpus"


def png(width, height, color_type=6, bit_depth=8, seed=0, interlace=0, palette=None):
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[color_type]
    row_bytes = (width * channels * bit_depth + 7) // 8
    raw = b"".join(bytes([y % 5]) + bytes((seed + x * 37 + y * 11) % 256 for x in range(row_bytes))
                   for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth,
                                                            color_type, 0, 0, interlace))
    if color_type == 3:
        out += chunk(b"PLTE", palette or bytes(range(48)))
    return out + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def write(target, name, data):
    folder = corpus / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data if isinstance(data, bytes) else data.encode())


images = {
    "rgba8x8.png": png(8, 8),
    "rgb5x3.png": png(5, 3, color_type=2),
    "gray16.png": png(4, 4, color_type=0, bit_depth=16),
    "palette.png": png(6, 2, color_type=3, bit_depth=4),
    "gray_alpha_interlaced.png": png(9, 7, color_type=4, interlace=1),
}
for name, data in images.items():
    write("png_reader", name, data)
write("png_reader", "bmp2x2.bmp", struct.pack("<2sIHHIIiiHHIIiiII", b"BM", 70, 0, 0, 54, 40, 2, 2,
                                               1, 32, 0, 16, 2835, 2835, 0, 0) + bytes(range(16)))
write("png_reader", "tga2x1.tga", bytes([0, 0, 2]) + bytes(9) + struct.pack("<HHBB", 2, 1, 24, 0)
      + bytes([1, 2, 3, 4, 5, 6]))


def jpegs():
    """Baseline, progressive, subsampled, grey and CMYK JPEGs (Pillow: python3-pil, which
    python3-matplotlib brings), 19 x 13 so the blocks and MCUs end part-way."""
    import io
    from PIL import Image
    image = Image.new("RGB", (19, 13))
    image.putdata([((x * 37 + y * 11) % 256, (x * 7) % 256, (y * 29) % 256)
                   for y in range(13) for x in range(19)])
    for name, mode, options in (("baseline444.jpg", "RGB", {"quality": 90, "subsampling": 0}),
                                ("progressive420.jpg", "RGB", {"quality": 75, "progressive": True}),
                                ("grey_progressive.jpg", "L", {"progressive": True}),
                                ("cmyk.jpg", "CMYK", {"quality": 50})):
        out = io.BytesIO()
        image.convert(mode).save(out, "JPEG", **options)
        write("png_reader", name, out.getvalue())


jpegs()

a, b = png(8, 8), png(8, 8, seed=3)
marker = b"\n--actual--\n"
write("compare", "identical", b"\n" + a)
write("compare", "pixel_fail", b"--fail 0.01 --failpercent 5\n" + a + marker + b)
write("compare", "flip", b"--metric flip --ppd 40 --threshold 0.1\n" + a + marker + b)
write("compare", "ssim_diff", b"--metric ssim -q --diff d.png --amplify 4\n" + a + marker + b)
write("compare", "hardfail", b"--hardfail 0.5 --allowfailures 3 --warn 0.001 --hardwarn 0.2\n"
      + a + marker + b)
write("compare", "sizes_differ", b"--warnpercent 1\n" + a + marker + png(5, 3, color_type=2))
write("compare", "report", b"--report r\n" + a + marker + b)

meshes = root / "tests" / "sim" / "data"
# First byte: (byte >> 1) % 3 = vertex order File/FirstUse/RowMajorZX; bit 0 (set for OBJ) chose
# the type when one target took both (mesh_fuzz.h).
for selector, order in ((0, "file"), (2, "firstuse"), (4, "rowmajor")):
    write("mesh_ase", f"quad_ase_{order}", bytes([selector]) + (meshes / "quad.ase").read_bytes())
    write("mesh_obj", f"pyramid_obj_{order}",
          bytes([selector | 1]) + (meshes / "pyramid.obj").read_bytes())
write("mesh_obj", "lines_obj", b"\x01" + (meshes / "lines.obj").read_bytes())
write("mesh_obj", "water_grid_obj", b"\x05" + (root / "assets/meshes/water_grid.obj").read_bytes())

write("toml_scene", "rope.toml", """# a rope hanging from one end
[scene]
name = "rope"
seconds = 4.0
[solver]
integrator = "rk4"
dt = 1e-3
[[particles]]
count = 20
mass = 0.05
position = { x = "0.1 * i", y = "1.0", z = "0" }
fixed = [0]
[[forces]]
kind = "spring"
ks = 200
kd = 0.5
[[forces]]
kind = "gravity"
g = [0.0, -9.81, 0.0]
""")
write("toml_scene", "types.toml", """title = 'literal \\n'
multi = \"\"\"
two\\tlines\"\"\"
int = 0x1F
oct = 0o17
bin = 0b101
float = -1.5e-3
inf = inf
nan = nan
date = 1979-05-27T07:32:00-08:00
local = 07:32:00
nested = [[1, 2], ["a", 'b'], [{x = 1}]]
[a.b."quoted key"]
flag = true
[[a.list]]
[[a.list]]
v = 1_000
""")
write("toml_scene", "error_unterminated", "[scene\nname = \"x\n")

for i, formula in enumerate(["sin(t) * x + cos(y)", "x^2 + y^2 - z", "t < 1 ? 1 : sqrt(abs(vz))",
                             "min(x, y, z) + max(vx, vy) + sum(1, 2, 3) + avg(x, t)",
                             "exp(-t / 0.5) * ln(2) + log10(1e3) + log2(8)", "_pi * rint(t) + _e",
                             "(x > 0) && (y < 0) || !(z == 3)", "1e308 * 10 / 0 + sign(-x)",
                             "a=1", "x+", "sin(", "tanh(atanh(0.5)) + asinh(sinh(1))"]):
    write("expression", f"formula{i:02d}", formula)
