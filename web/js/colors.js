// Colour code of identities, shared by the video overlay and the panels.

export const kRoleColors = {
  master: '#f5b83d',
  known: '#3ecf8e',
  stranger: '#ff5d5d',
  undecided: '#8fa3bf',
};

/** 'master' | 'known' | 'stranger' | 'undecided' for a track's identity. */
export function role_of(identity) {
  if (!identity) return 'undecided';
  const decided = identity.votes >= 1 && (identity.person_id !== null || identity.role === 'stranger');
  if (!decided) return 'undecided';
  return identity.role ?? 'undecided';
}

export function label_of(track) {
  const id = track.identity ?? {};
  const role = role_of(id);
  if (role === 'undecided') {
    const share = typeof id.share === 'number' && id.votes ? ` ${Math.round(id.share * 100)}%` : '';
    return `#${track.id} ?${share}`;
  }
  if (role === 'stranger') return `#${track.id} stranger`;
  return `#${track.id} ${id.name ?? id.person_id}${role === 'master' ? ' ★' : ''}`;
}
