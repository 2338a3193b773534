/*
 * PolySmoothExpatFix: lets VTK 9.1/9.2 read XML files with appended data again when it runs on an
 * expat with "reparse deferral" (expat >= 2.6.0, and Debian 12's 2.5.0 since its security update
 * for CVE-2023-52425).
 *
 * vtkXMLDataParser feeds expat the file in blocks and stops it at the start of the appended
 * section, which is raw binary after a '_' and no XML at all. A parser that defers reparsing keeps
 * the end of a block back until more data arrives, so it runs on into the binary and reports
 * "not well-formed (invalid token)" or "junk after document element": every .vtp/.vtu/.vti that
 * ParaView or VTK wrote with their default (appended) mode, and the pieces that
 * RedistributeDataSet sends between ranks, fail to load. VTK 9.3 fixed this in vtkXMLParser by
 * turning the deferral off on each parser it creates; this library does the same from outside:
 * it defines XML_ParserCreate and XML_ParserReset, calls expat's own, then turns deferral off.
 *
 * How it gets in front of expat:
 * - the polysmooth command links it, so its definitions come before libexpat's for every library
 *   the command loads (the dynamic linker searches the executable's direct dependencies first);
 * - anything else (pvbatch, pvserver, paraview, python3) loads it with
 *   LD_PRELOAD=<prefix>/lib/libPolySmoothExpatFix.so.
 * Turning deferral off only restores expat's behaviour before 2.6.0 for these parsers.
 */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif

#include "polysmooth_expat_fix.h"

#include <dlfcn.h>
#include <expat.h>
#include <stddef.h>

typedef XML_Parser (*polysmooth_parser_create_fn)(const XML_Char*);
typedef XML_Bool (*polysmooth_parser_reset_fn)(XML_Parser, const XML_Char*);

static void* polysmooth_next_symbol(const char* name)
{
  /* The definition after this library's in the search order: expat's. */
  return dlsym(RTLD_NEXT, name);
}

XML_Parser XML_ParserCreate(const XML_Char* encoding)
{
  polysmooth_parser_create_fn create =
    (polysmooth_parser_create_fn)polysmooth_next_symbol("XML_ParserCreate");
  XML_Parser parser = create ? create(encoding) : NULL;
  if (parser)
  {
    XML_SetReparseDeferralEnabled(parser, XML_FALSE);
  }
  return parser;
}

XML_Bool XML_ParserReset(XML_Parser parser, const XML_Char* encoding)
{
  /* A reset restores expat's defaults, deferral included. */
  polysmooth_parser_reset_fn reset =
    (polysmooth_parser_reset_fn)polysmooth_next_symbol("XML_ParserReset");
  XML_Bool done = reset ? reset(parser, encoding) : XML_FALSE;
  if (done)
  {
    XML_SetReparseDeferralEnabled(parser, XML_FALSE);
  }
  return done;
}

int polysmooth_expat_fix_active(void)
{
  /* Active when the XML_ParserCreate that libraries resolve to is this one. */
  void* resolved = dlsym(RTLD_DEFAULT, "XML_ParserCreate");
  return resolved == (void*)&XML_ParserCreate;
}
