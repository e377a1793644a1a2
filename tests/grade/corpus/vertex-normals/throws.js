  throw new Error('not done yet');
