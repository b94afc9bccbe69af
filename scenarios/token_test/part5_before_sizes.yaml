# Token Test Part V (thesis §5.2.1, sequencing): "Before touching the large red square, touch the
# large red circle." — the large red circle first, then the large red square, nothing else.
name: token-part5-before-sizes
seed: 140
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Before touching the large red square, touch the large red circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_red_circle, large_red_square], only: true, in_order: true}
  - {never: {said: "can't"}}
