# Token Test Part V (thesis §5.2.2, a correction): "Touch the yellow square." … "No, the green
# circle." — the running plan is revised: the hand touches the green circle and nothing else.
name: token-part5-correction-2
seed: 143
duration: 24
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the yellow square."}
  - {at: 4.5, say: "No, the green circle."}
expect:
  - {within: 22, touched: [large_green_circle], only: true}
  - {never: {said: "can't"}}
