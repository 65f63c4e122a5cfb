//! Disjoint sets (union–find with path halving): the partition of a model's coordinates into
//! the subsystems that M, C and K couple, and of nearly equal eigenvalues into clusters.

/// A partition of 0..n into disjoint sets, merged pair by pair.
#[derive(Clone, Debug)]
pub(crate) struct DisjointSets {
    parent: Vec<usize>,
}

impl DisjointSets {
    /// Every element in a set of its own.
    pub(crate) fn new(n: usize) -> DisjointSets {
        DisjointSets {
            parent: (0..n).collect(),
        }
    }

    /// The representative of the set of `i`: its smallest element.
    pub(crate) fn root(&mut self, mut i: usize) -> usize {
        while self.parent[i] != i {
            self.parent[i] = self.parent[self.parent[i]];
            i = self.parent[i];
        }
        i
    }

    /// Merges the sets of `a` and `b`.
    pub(crate) fn join(&mut self, a: usize, b: usize) {
        let (a, b) = (self.root(a), self.root(b));
        self.parent[a.max(b)] = a.min(b);
    }

    /// The sets, each in ascending order, in the order of their smallest element.
    pub(crate) fn sets(mut self) -> Vec<Vec<usize>> {
        let n = self.parent.len();
        let mut index_of_root = vec![usize::MAX; n];
        let mut sets: Vec<Vec<usize>> = Vec::new();
        for i in 0..n {
            let r = self.root(i);
            if index_of_root[r] == usize::MAX {
                index_of_root[r] = sets.len();
                sets.push(Vec::new());
            }
            sets[index_of_root[r]].push(i);
        }
        sets
    }
}

#[cfg(test)]
mod tests {
    use super::DisjointSets;

    #[test]
    fn joined_elements_share_a_set_in_order() {
        let mut sets = DisjointSets::new(6);
        sets.join(4, 1);
        sets.join(5, 3);
        sets.join(3, 1);
        assert_eq!(sets.root(5), 1);
        assert_eq!(sets.sets(), vec![vec![0], vec![1, 3, 4, 5], vec![2]]);
        assert!(DisjointSets::new(0).sets().is_empty());
    }
}
