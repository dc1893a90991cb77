# irl recognizer eval configs/gestures/eval_depth.yaml: the gesture recogniser on the
# depth recordings of tools/make_gesture_bank --depth (hand found by the depth tracker).
environment: {plugin: cleaning_table}
recognizer: {plugin: gesture_gwr}
bank: banks/gestures/manifest_depth.csv
