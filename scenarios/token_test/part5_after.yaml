# Token Test Part V (thesis §5.2.1, sequencing): "Touch the blue square after touching the red
# square." — the red square first, then the blue square, nothing else.
name: token-part5-after
seed: 137
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the blue square after touching the red square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_red_square, large_blue_square], only: true, in_order: true}
  - {never: {said: "can't"}}
