# Token Test Part V (thesis §5.2.2, a correction): "Touch the red square." … "No, the red circle."
# — the running plan is revised: the hand touches the red circle and nothing else.
name: token-part5-correction-3
seed: 144
duration: 24
motivations: [collision, social]
scene:
  board: {tokens: large, gap: 0.02}   # the Token Test's board, laid out from the seed
events:
  - {at: 2.0, say: "Touch the red square."}
  - {at: 4.5, say: "No, the red circle."}
expect:
  - {within: 22, touched: [large_red_circle], only: true}
  - {never: {said: "can't"}}
