# The paper's three experiments (experiments/paper.yaml) under the paper's protocol: in
# each of 10 replicates one teacher, a speaker and a gesturing subject of the banks
# (each of the 10 teaches once), whose first 4 takes of every class train the
# recognisers and whose other takes are the advice (configs/feedback/teacher.yaml;
# docs/feedback.md, "The teacher split"). Its banks, made once:
#   tools/make_speech_bank --takes 8 --out banks/speech_teacher
#   tools/make_gesture_bank --takes 8 --out banks/gestures_teacher
# then `irl run experiments/paper_protocol.yaml` and `tools/report results`; the
# results go to results/{thresholds,modalities,affordances}_teacher/.
description: thresholds, modalities and affordance availability with one teacher per replicate
experiments:
  - paper_protocol/thresholds.yaml
  - paper_protocol/modalities.yaml
  - paper_protocol/affordances.yaml
