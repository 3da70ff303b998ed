"""Shared by the config generators: notes files and writing configs/thesis/<name>.yaml."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def write_config(name, text):
    """Replaces NOTES_PLACEHOLDER by experiments/gen/<name>_notes.md (indented as a YAML block
    scalar under `notes: |`) and writes configs/thesis/<name>.yaml."""
    notes_path = os.path.join(HERE, f"{name}_notes.md")
    notes = open(notes_path).read().rstrip("\n") if os.path.exists(notes_path) else "(notes pending)"
    text = text.replace("NOTES_PLACEHOLDER", notes.replace("\n", "\n      "))
    path = os.path.join(HERE, "..", "..", "configs", "thesis", f"{name}.yaml")
    with open(path, "w") as f:
        f.write(text)
    print("wrote", os.path.relpath(path))
