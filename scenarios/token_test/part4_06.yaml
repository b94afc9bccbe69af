# Token Test Part IV (Section 3): two referents, each with its size: "Touch the large red circle
# and the small yellow square." — the hand touches exactly those two, in the order said.
name: token-part4-06
seed: 133
duration: 36
motivations: [collision, social]
scene:
  board: {tokens: all, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the large red circle and the small yellow square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_red_circle, small_yellow_square], only: true, in_order: true}
  - {never: {said: "can't"}}
