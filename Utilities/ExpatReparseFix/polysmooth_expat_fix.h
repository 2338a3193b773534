/* PolySmoothExpatFix (see polysmooth_expat_fix.c): expat reparse deferral off for VTK's parsers. */
#ifndef polysmooth_expat_fix_h
#define polysmooth_expat_fix_h

#ifdef __cplusplus
extern "C"
{
#endif

/* 1 when XML parsers created through XML_ParserCreate in this process get deferral turned off
 * (this library comes before libexpat in the symbol search order), else 0. */
int polysmooth_expat_fix_active(void);

#ifdef __cplusplus
}
#endif

#endif
