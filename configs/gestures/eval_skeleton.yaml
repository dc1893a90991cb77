# irl recognizer eval configs/gestures/eval_skeleton.yaml: the gesture recogniser on
# the skeleton recordings of tools/make_gesture_bank (test subjects unseen).
environment: {plugin: cleaning_table}
recognizer: {plugin: gesture_gwr}
bank: banks/gestures/manifest.csv
