# expect-key: contact.restitution_normal
contact:
  restitution_normal: 1.2
