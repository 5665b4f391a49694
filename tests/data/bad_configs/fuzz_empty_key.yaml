na1, 0.ller: fdoacm}
disturbance:
  scale: 1
!