#!/usr/bin/env python3
"""Writes configs/thesis/table_3_4.yaml: thesis Table 3.4 (CThead), as table_3_3.py does for the
hydrogen data, with the thesis's CThead transfer function (skin and bone, mapped to 0..3272)."""
from genlib import write_config
import table_3_3 as t33

PUB = {"45,45,45": ((365.85, 276.57, 141.71), (96.88, 84.40, 54.61)),
       "0,90,0": ((401.67, 448.60, 244.36), (103.23, 112.50, 74.18)),
       "45,0,45": ((344.49, 351.67, 183.01), (98.68, 100.98, 64.68))}


def main():
    text = t33.build(
        experiment="thesis/table_3_4", name="table_3_4", dataset="ct12", published=PUB,
        title="Thesis Table 3.4: CThead, sampling methods and adaptive termination",
        datasets="""  ct12:
CTHEAD_12BIT_DATASET""",
        step_params="width: 400, height: 400, transfer: cthead, reference_step: 0.5",
        what="CThead", generator="experiments/gen/table_3_4.py",
        reference="trilinear, step 0.5, no termination")
    write_config("table_3_4", text)


if __name__ == "__main__":
    main()
