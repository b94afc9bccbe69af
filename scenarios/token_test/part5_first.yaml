# Token Test Part V (thesis §5.2.1, sequencing): "First touch the yellow circle, then touch the
# blue square." — the yellow circle first, then the blue square, nothing else.
name: token-part5-first
seed: 162
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "First touch the yellow circle, then touch the blue square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_yellow_circle, large_blue_square], only: true, in_order: true}
  - {never: {said: "can't"}}
