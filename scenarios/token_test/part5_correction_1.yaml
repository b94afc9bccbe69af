# Token Test Part V (thesis §5.2.2, a correction): "Touch the blue square." … "No, the green
# square." — the running plan is revised: the hand touches the green square and nothing else.
name: token-part5-correction-1
seed: 142
duration: 24
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the blue square."}
  - {at: 4.5, say: "No, the green square."}
expect:
  - {within: 22, touched: [large_green_square], only: true}
  - {never: {said: "can't"}}
