# expect-key: contact.restitution_tangential
contact:
  restitution_tangential: 0
