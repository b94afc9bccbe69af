# Speech from audio (thesis §4.5.5): the person's request is a recording
# (touch_green_and_red.wav, made with `osm speak`), which the speech recognizer decodes over
# Trisk's own grammar and lexicon before the parser reads it — as Trisk heard its person through
# a headset microphone and Sphinx. Needs a build with speech.
name: speech-touch-by-voice
seed: 5
duration: 40
motivations: [collision, social]
scene:
  objects:
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.1, at: [0.42, 0.16]}
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, at: [0.48, -0.14]}
    - {id: blue_block, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.1, at: [0.55, 0.02]}
events:
  - {at: 2.0, say_audio: touch_green_and_red.wav}
expect:
  - {said: "^okay$"}
  - {within: 38, touched: [green_block, red_block], in_order: true}
  - {never: {touched: [blue_block]}}
  - {never: {said: "can't"}}
