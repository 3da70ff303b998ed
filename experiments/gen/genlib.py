"""Shared by the config generators: notes files and writing configs/thesis/<name>.yaml."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))


# CThead as the thesis read it (113 slices of 256 x 256, 12-bit big-endian, slices 2 units apart):
# the body of a dataset entry, indented under its name; configs write CTHEAD_12BIT_DATASET there.
CTHEAD_12BIT_DATASET = """    stage: source.raw
    params: {path: ../../../shared/data/volumes/cthead/CThead.%d, dims: [256, 256, 113], type: uint16, endian: big, spacing: [1, 1, 2]}"""


def run_block(repeats, warmups, images):
    """The repeats / warmups / outputs lines of a config (meshes never written)."""
    return (f"repeats: {repeats}\nwarmups: {warmups}\n\noutputs:\n  meshes: false\n"
            f"  images: {'true' if images else 'false'}")


def write_config(name, text):
    """Replaces NOTES_PLACEHOLDER by experiments/gen/<name>_notes.md (indented as a YAML block
    scalar under `notes: |`) and CTHEAD_12BIT_DATASET by its text, and writes
    configs/thesis/<name>.yaml."""
    notes_path = os.path.join(HERE, f"{name}_notes.md")
    notes = open(notes_path).read().rstrip("\n") if os.path.exists(notes_path) else "(notes pending)"
    text = text.replace("NOTES_PLACEHOLDER", notes.replace("\n", "\n      "))
    text = text.replace("CTHEAD_12BIT_DATASET", CTHEAD_12BIT_DATASET)
    path = os.path.join(HERE, "..", "..", "configs", "thesis", f"{name}.yaml")
    with open(path, "w") as f:
        f.write(text)
    print("wrote", os.path.relpath(path))


def surface_steps(render_params):
    """The steps shared by the soft-object configs: marching cubes at 0.5, topology, vertex error
    against the exact field, and an Embree render framed on the volume (render_params: the YAML
    flow map's inside, e.g. "view: [-60, 0, 0], width: 200")."""
    return ("  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0.5}}\n"
            "  - {stage: metric.mesh_topology, label: topo}\n"
            "  - {stage: metric.mesh_vs_analytic, label: err}\n"
            "  - {stage: metric.mesh_render, label: render, inputs: {mesh: mc, volume: dataset}, params: {" + render_params + "}}")


RUN_WITH_IMAGES = run_block(3, 1, True)

# Table columns of the soft-object work counters (finite-radius evaluations against all pairs).
EVALUATION_COLUMNS = """      - {header: "primitive evaluations", column: source.primitive_evaluations}
      - {header: "all pairs", column: source.all_pairs_evaluations}
      - {header: "saved", column: source.saved_fraction}"""
