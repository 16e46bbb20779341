/* remove_tree.h - a directory a test wrote and everything under it
 * removed, as nftw walks it from the leaves up without following links.
 * Header-only: each test program is built on its own. */
#ifndef NUTATE_TESTS_REMOVE_TREE_H
#define NUTATE_TESTS_REMOVE_TREE_H

#include <ftw.h>
#include <stdio.h>

static inline int remove_tree_entry(const char *path, const struct stat *s,
				    int flag, struct FTW *ftw)
{
	(void)s, (void)flag, (void)ftw;
	return remove(path);
}

/* 0, or -1 when the walk or a removal failed. */
static inline int remove_tree(const char *dir)
{
	return nftw(dir, remove_tree_entry, 16, FTW_DEPTH | FTW_PHYS);
}

#endif
